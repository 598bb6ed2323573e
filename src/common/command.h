#pragma once
// The subcommands of the knudsen binary register themselves here, one source file each under
// src/commands/, so adding a command touches no shared file.
#include <string>

namespace knudsen {

using CommandFn = int (*)(int argc, char** argv);

struct CommandRegistration {
  CommandRegistration(const char* name, const char* summary, CommandFn fn);
};

CommandFn find_command(const std::string& name);
std::string command_list();

}  // namespace knudsen
