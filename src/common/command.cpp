#include "common/command.h"

#include <map>
#include <utility>

namespace knudsen {
namespace {
struct Entry {
  std::string summary;
  CommandFn fn;
};
std::map<std::string, Entry>& registry() {
  static std::map<std::string, Entry> r;
  return r;
}
}  // namespace

CommandRegistration::CommandRegistration(const char* name, const char* summary, CommandFn fn) {
  registry()[name] = Entry{summary, fn};
}

CommandRegistration::CommandRegistration(const char* name, const char* summary,
                                         std::vector<ParamSpec> specs, ParsedCommandFn fn)
    : CommandRegistration(name, summary,
                          [name, specs = std::move(specs), fn](int argc, char** argv) {
                            return fn(Params::parse(name, specs, argc, argv), argc, argv);
                          }) {}

CommandFn find_command(const std::string& name) {
  auto it = registry().find(name);
  return it == registry().end() ? nullptr : it->second.fn;
}

std::string command_list() {
  std::string out;
  for (const auto& [name, e] : registry())
    out += "  " + name + std::string(8 - std::min<size_t>(7, name.size()), ' ') + e.summary + "\n";
  return out;
}

}  // namespace knudsen
