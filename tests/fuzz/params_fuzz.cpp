// libFuzzer target for the parameter dictionary (src/common/params.*): the scene file and the
// command line. An input is a scene file's text, a NUL byte, then NUL-separated arguments; the
// scene is passed as --scene FILE when the text is not empty. Every parameter kind is declared.
// Anything but UsageError or HelpRequested escaping Params, or a crash, is a bug.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "commands/scene_specs.h"
#include "common/error.h"
#include "common/params.h"
#include "common/scene_keys.h"

namespace {

const std::vector<knudsen::ParamSpec>& specs() {
  using K = knudsen::ParamKind;
  static const std::vector<knudsen::ParamSpec> s = knudsen::with_foreign_scene_keys(
      {
          {"N", K::Integer, 187, "number of rods"},
          {"e", K::Real, 0.9999, "coefficient of restitution"},
          {"duration", K::Real, nullptr, "averaging time"},
          {"init", K::Choice, "cluster", "initial condition", {"cluster", "homogeneous"}},
          {"label", K::Text, "x", "a string"},
          {"bin", K::Real, nullptr, "bin width", {}, true},
          {"out", K::Text, nullptr, "output file", {}, false, false},
          {"quiet", K::Switch, nullptr, "no progress", {}, false, false},
      },
      knudsen::commands::scene_commands());
  return s;
}

// Reads every parameter back the way a command does.
void use(const knudsen::Params& p) {
  for (const auto& s : specs()) {
    if (!p.has(s.name)) continue;
    switch (s.kind) {
      case knudsen::ParamKind::Integer:
        (void)p.integer(s.name);
        break;
      case knudsen::ParamKind::Real:
        (void)p.real(s.name);
        break;
      case knudsen::ParamKind::Text:
      case knudsen::ParamKind::Choice:
        (void)p.text(s.name);
        break;
      case knudsen::ParamKind::Switch:
        (void)p.on(s.name);
        break;
    }
    (void)p.origin(s.name);
  }
  (void)p.to_json().dump();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string scene_path = [] {
    static const std::string path = "knudsen-fuzz-scene-" + std::to_string(::getpid()) + ".json";
    std::atexit([] { std::remove(path.c_str()); });
    return path;
  }();
  const std::string input(reinterpret_cast<const char*>(data), size);
  const std::size_t cut = input.find('\0');
  const std::string scene = input.substr(0, cut);
  std::vector<std::string> args = {"knudsen", "md"};
  if (!scene.empty()) {
    std::ofstream(scene_path, std::ios::binary | std::ios::trunc) << scene;
    args.push_back("--scene");
    args.push_back(scene_path);
  }
  for (std::size_t at = cut; at != std::string::npos && at < input.size() && args.size() < 40;) {
    const std::size_t next = input.find('\0', at + 1);
    args.push_back(
        input.substr(at + 1, next == std::string::npos ? std::string::npos : next - at - 1));
    at = next;
  }
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  try {
    use(knudsen::Params::parse("md", specs(), static_cast<int>(args.size()), argv.data()));
  } catch (const knudsen::UsageError&) {
  } catch (const knudsen::HelpRequested&) {
  }
  return 0;
}
