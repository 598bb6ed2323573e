#include "analysis/provenance.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "common/error.h"
#include "common/json_file.h"

namespace knudsen::analysis {

Source parse_source(const std::string& line, const std::string& path) {
  std::istringstream in(line);
  std::string what, how, extra;
  in >> what >> how >> extra;
  Source s;
  if (what == "release" && (how == "match" || how == "stale") && extra.empty()) {
    s.from_release = true;
    s.stale = how == "stale";
    return s;
  }
  if (what == "run" && (how == "quick" || how == "default" || how == "paper") && extra.empty()) {
    s.fidelity = how;
    return s;
  }
  throw UsageError(path + ": a source is \"release match\", \"release stale\" or \"run " +
                   "quick|default|paper\" (got \"" + line + "\")");
}

std::map<std::string, Source> read_sources(const std::string& dir, const DataLocation& where) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(dir))
    throw UsageError("--sources: " + dir + " is not a directory (the pipeline writes it)");
  std::map<std::string, Source> out;
  for (const auto& f : fs::directory_iterator(dir)) {
    if (f.path().extension() != ".txt") continue;
    std::ifstream in(f.path());
    std::string line;
    std::getline(in, line);
    Source s = parse_source(line, f.path().string());
    const std::string stem = f.path().stem().string();
    if (s.from_release) {
      const std::string data = where.path(stem);
      s.release_version =
          value_at(read_json_file(data, "md result"), "/meta/version", data).get<std::string>();
    }
    out.emplace(stem, std::move(s));
  }
  if (out.empty()) throw UsageError("--sources: " + dir + " names no MD run (<stem>.txt)");
  return out;
}

}  // namespace knudsen::analysis
