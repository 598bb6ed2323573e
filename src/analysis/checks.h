#pragma once
// The figure-data checks of `make check`: each compares a quantity measured on a data file with
// what the physics requires, within a tolerance made from the data's own error bars (or, for a
// model profile, its own discretisation error). The plan (paper/checks.json) lists them:
//   {"checks": [{"figure": "fig5", "kind": "dilute-density", "md": "fig5-N187"}, ...]}
// where "md", "model", "other", "models" and "collision" (a `knudsen collision` result) name data
// files by their stem; the file read is
// DIR/STEM SUFFIX.json, so one plan serves every fidelity.
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace knudsen::analysis {

// What a check measures, by name, for the report's words (report/checks_text); Unnamed: the
// quantity's text alone (a file that cannot be read).
enum class Quantity {
  Unnamed,
  Mass,                // the mass integral against N
  Transient,           // the transient against the relaxation (start, slowest)
  Eq17Density,         // the dilute density against Eq. (17) at the boundary region
  CentreDensity,       // the dilute density against 1/(L/d - N)
  CentreDensityBound,  // the dilute density at least 1/(L/d - N)
  OneCommuterDensity,  // the dilute density at k = 1 against 1/(L/d - N)
  PlateauT,            // the dilute temperature against footnote 27
  ExchangeDilute,      // the largest |E_exch| in the dilute region
  ExchangePeak,        // the position of the largest E_exch minus x1
  ExchangeWall,        // the largest E_exch minus E_exch at the right wall
  XcmBound,            // the largest x_CM against L/d - (N-1)/2
  FitInBracket,        // the fit of C inside its bracket
  RiseWidening,        // the model's rise width at e minus at e_before
  ShootingN0,          // shooting n(0) over the exact solution's
  ShootingT,           // shooting T(x) against the exact solution
  Momentum,            // v1' + v2' against v1 + v2
  RelativeVelocity,    // v2' - v1' against -e (v2 - v1)
  ClosestApproach,     // the closest approach of the centres against d
};

// What a check measures: its words as the command line prints them, and its name.
struct Label {
  std::string text;
  Quantity name = Quantity::Unnamed;
};

struct CheckResult {
  std::string figure, quantity, file;
  Quantity quantity_name = Quantity::Unnamed;  // the same, by name, for the report
  // What the report's words name beside the quantity: the start and the slowest summary of a
  // transient (runs/summaries.h names), the two e of a widening.
  std::string start, slowest;
  double e = NAN, e_before = NAN;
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

}  // namespace knudsen::analysis
