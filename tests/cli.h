#pragma once
// Running the knudsen binary from tests, as a user would.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

namespace knudsen::test {

struct CliRun {
  int status;       // exit status, -1 when killed by a signal
  std::string err;  // what it printed on stderr
};

// A scratch file name of this process, in its own folder under the system's temporary
// directory: ctest runs test cases as parallel processes, and nothing may land in the tree.
inline std::string scratch(const std::string& name) {
  static const std::string dir = [] {
    const auto d =
        std::filesystem::temp_directory_path() / ("knudsen-test-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d.string();
  }();
  return dir + "/" + name;
}

inline CliRun run_cli(const std::string& args) {
  const std::string errfile = scratch("cli_stderr.txt");
  const std::string cmd =
      std::string(KNUDSEN_BINARY) + " " + args + " 2>" + errfile + " >/dev/null";
  const int rc = std::system(cmd.c_str());
  std::ifstream in(errfile);
  std::string err((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::remove(errfile.c_str());
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, err};
}

inline bool file_exists(const std::string& f) {
  return std::ifstream(f).good();
}

inline nlohmann::json read_json(const std::string& f) {
  std::ifstream in(f);
  return nlohmann::json::parse(in);
}

inline std::string write_temp(const std::string& name, const std::string& contents) {
  std::ofstream(name) << contents;
  return name;
}

}  // namespace knudsen::test
