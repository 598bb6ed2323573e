#pragma once
// Where each MD result of a report comes from: taken from the paper-fidelity release
// (results/paper/), with or without this build still making the release's bits, or run by this
// build at a fidelity. The pipeline writes one line per MD run into a sources directory,
// <dir>/<stem>.txt: "release match", "release stale" or "run quick|default|paper"
// (paper/pipeline.mk); the report states it on its title page and in every caption
// (report/provenance_numbers.h).
#include <map>
#include <string>

#include "analysis/checks.h"

namespace knudsen::analysis {

struct Source {
  bool from_release = false;
  bool stale = false;           // from the release, whose bits this build no longer makes
  std::string fidelity;         // of a run by this build
  std::string release_version;  // the binary that made a released result
};

// One line of a sources file; a UsageError naming `path` when it is none of the forms above.
Source parse_source(const std::string& line, const std::string& path);

// Every <stem>.txt of `dir`, by stem; the released ones get the version of their data
// (meta.version of where.path(stem)).
std::map<std::string, Source> read_sources(const std::string& dir, const DataLocation& where);

}  // namespace knudsen::analysis
