#pragma once
// Running the knudsen binary from tests, as a user would.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

namespace knudsen::test {

struct CliRun {
  int status;       // exit status, -1 when killed by a signal
  std::string err;  // what it printed on stderr
};

inline CliRun run_cli(const std::string& args) {
  const std::string errfile = std::to_string(::getpid()) + "_cli_stderr.txt";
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

// A scratch file name of this process: ctest runs test cases as parallel processes in one folder.
inline std::string scratch(const std::string& name) {
  return std::to_string(::getpid()) + "_" + name;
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
