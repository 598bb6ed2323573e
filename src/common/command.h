#pragma once
// The subcommands of the knudsen binary register themselves here, one source file each under
// src/commands/, so adding a command touches no shared file.
#include <functional>
#include <string>
#include <vector>

#include "common/params.h"

namespace knudsen {

using CommandFn = std::function<int(int argc, char** argv)>;
// The body of a command of fixed parameters, given them parsed (argc, argv for provenance).
using ParsedCommandFn = int (*)(const Params& p, int argc, char** argv);

struct CommandRegistration {
  CommandRegistration(const char* name, const char* summary, CommandFn fn);
  // A command whose parameters are `specs`: they are parsed as Params::parse does (its usage,
  // --help and one-line errors) before `fn` runs.
  CommandRegistration(const char* name, const char* summary, std::vector<ParamSpec> specs,
                      ParsedCommandFn fn);
};

CommandFn find_command(const std::string& name);
std::string command_list();

}  // namespace knudsen
