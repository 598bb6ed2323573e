#pragma once
// The paper's testable statements, each measured on this build's data and given a verdict by one
// stated rule, for the report's claims table.
//
// A claim is a measured number v with its standard error s (0 for a number that is exact to
// round-off, such as a model's or a strict bound over a whole trace) and the interval [lo, hi]
// of values the paper's statement allows, its own stated precision included. With the 3s range
// R = [v - 3s, v + 3s]:
//   confirmed       R lies inside [lo, hi];
//   disagrees       R lies wholly outside [lo, hi];
//   not settled     R straddles an end of the interval, or the error estimate is not converged
//                   (or not finite).
// So a verdict is given only when the measurement is precise enough to decide it, and the same
// claim moves from "not settled" to a verdict as the fidelity of the build rises.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "pipeline/checks.h"
#include "pipeline/latex_numbers.h"
#include "pipeline/report_numbers.h"
#include "pipeline/run_data.h"

namespace knudsen::pipeline {

constexpr double kClaimSigmas = 3.0;

enum class Verdict { Confirmed, Disagrees, NotSettled };
const char* verdict_name(Verdict v);

struct Claim {
  std::string statement;  // the paper's statement (LaTeX)
  std::string measured;   // what is measured, on which scene (LaTeX)
  std::string allowed;    // the interval the statement allows, in words (LaTeX)
  double value = 0, error = 0;
  bool converged = true;
  double lo = 0, hi = 0;
  int digits = 3;  // significant digits of the value in the table
};

Verdict verdict(const Claim& c);

// A measured MD quantity: from the result's meta.observables summary when the run wrote one
// ({"value", "error", "converged"}), else from the profile (window mean or spread, with the
// blocking errors; converged when every visited bin reached its blocking plateau).
struct Observed {
  double value = 0, error = 0;
  bool converged = false;
};
Observed observed_dilute_n(const MdResult& m);   // "dilute_n", else the dilute window's mean
Observed observed_plateau_T(const MdResult& m);  // "plateau_T", else the dilute window's mean

// The claims the plan's "claims" section names data for (paper/checks.json), measured. The MD
// transition widths are those of the report (the replicas of the width scenes).
std::vector<Claim> measure_claims(const nlohmann::json& plan, const DataLocation& where,
                                  const std::vector<WidthRow>& widths);

// The table body (one row per claim: statement & measured & value +- error & allowed & verdict)
// as \kn{claims}{table}, the counts of each verdict as \kn{claims}{confirmed} etc.
void claims_numbers(LatexNumbers& out, const std::vector<Claim>& claims);

}  // namespace knudsen::pipeline
