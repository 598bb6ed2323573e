#include "pipeline/provenance.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "common/error.h"
#include "common/json_file.h"

namespace knudsen::pipeline {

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

void provenance_numbers(LatexNumbers& out, const std::map<std::string, Source>& sources,
                        const std::string& fidelity) {
  std::vector<std::string> released, run, stale;
  std::map<std::string, std::vector<std::string>> run_at;
  std::string version;
  for (const auto& [stem, s] : sources) {
    const std::string name = "\\texttt{" + latex_text(stem) + "}";
    if (s.from_release) {
      released.push_back(name);
      if (s.stale) stale.push_back(name);
      version = s.release_version;
      out.set(stem, "source",
              "taken from the release, run by \\texttt{" + latex_text(s.release_version) + "}" +
                  (s.stale ? " (whose bits this build no longer makes)" : ""));
    } else {
      run.push_back(name);
      run_at[s.fidelity].push_back(name);
      out.set(stem, "source", "run by this build at " + s.fidelity + " fidelity");
    }
  }
  out.set("build", "fidelity",
          run.empty()        ? "paper (the release)"
          : released.empty() ? fidelity
                             : "mixed (per scene: the title page)");
  std::string text;
  if (!released.empty())
    text += "Taken from the paper-fidelity release (\\texttt{results/paper/}, run by \\texttt{" +
            latex_text(version) + "}), each with its relaxation runs: " + latex_join(released) +
            ".";
  for (const auto& [f, names] : run_at)
    text += std::string(text.empty() ? "" : " ") + "Run by this build at " + f +
            " fidelity: " + latex_join(names) + ".";
  if (!stale.empty())
    text += " This build no longer makes the release's bits (its state fingerprint differs), so " +
            latex_join(stale) + " are results of \\texttt{" + latex_text(version) +
            "}, not of this build.";
  out.set("build", "sources", text);
}

}  // namespace knudsen::pipeline
