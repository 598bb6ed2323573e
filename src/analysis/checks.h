#pragma once
// The figure-data checks of `make check`: each compares a quantity measured on a data file with
// what the physics requires, within a tolerance made from the data's own error bars (or, for a
// model profile, its own discretisation error). The plan (paper/checks.json) lists them:
//   {"checks": [{"figure": "fig5", "kind": "dilute-density", "md": "fig5-N187"}, ...]}
// where "md", "model", "other", "models" and "collision" (a `knudsen collision` result) name data
// files by their stem; the file read is
// DIR/STEM SUFFIX.json, so one plan serves every fidelity.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace knudsen::pipeline {

// What a check measures, as the command line prints it and as the report typesets it.
struct Label {
  std::string text, latex;
};

struct CheckResult {
  std::string figure, quantity, file;
  std::string quantity_latex;  // the same, for the report (LaTeX)
  double value = 0, expected = 0, tolerance = 0;
  bool passed = false;
  std::string
      relation;  // how value, expected and tolerance relate, e.g. "|value - expected| <= tol"
  // false when the quantity's error is not established (its run's summary is not converged):
  // the check is then neither passed nor failed, and `why` says why
  bool converged = true;
  std::string why;
  // false when a data file it needs is missing and the location allows that (a partial release)
  bool published = true;
};

struct DataLocation {
  std::string dir, suffix;
  bool missing_allowed = false;  // a missing data file leaves its checks unpublished, not failed
  std::string path(const std::string& stem) const { return dir + "/" + stem + suffix + ".json"; }
  // The inverse of path(): the stem of one of its files, or "" for any other string.
  std::string stem_of(const std::string& file) const {
    const std::string prefix = dir + "/", tail = suffix + ".json";
    if (file.size() <= prefix.size() + tail.size() || file.rfind(prefix, 0) != 0 ||
        file.compare(file.size() - tail.size(), tail.size(), tail) != 0)
      return "";
    return file.substr(prefix.size(), file.size() - prefix.size() - tail.size());
  }
};

// The kinds a plan may name, for the usage message.
std::vector<std::string> check_kinds();

// Runs one entry of the plan; an unknown kind or a missing field is a UsageError naming it.
std::vector<CheckResult> run_check(const nlohmann::json& entry, const DataLocation& where);

// Every entry; a data file that cannot be read fails its checks instead of stopping the rest.
std::vector<CheckResult> run_plan(const nlohmann::json& plan, const DataLocation& where);

// "PASS fig5 dilute density ñ (data/x.json): 0.00123 vs 0.00123, |value - expected| <= 2e-06";
// "NOT CONVERGED ..." with the reason for a quantity whose error is not established; "NOT
// PUBLISHED fig4: mass [the missing file]" for one whose data a partial release lacks.
std::string describe(const CheckResult& r);

}  // namespace knudsen::pipeline
