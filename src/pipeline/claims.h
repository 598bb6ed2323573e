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
//
// How long a not-settled claim of an MD summary needs (settling_time): with the run's averaging
// time T (in all, over its replicas) and its error falling as s(t) = s (T/t)^beta, the range
// clears the interval's nearer end at distance D from v when 3 s(t) = D, at
// t = T (3 s / D)^(1/beta). beta is the exponent measured on the run's nested prefixes
// (knudsen convergence: the slope of the quoted error's larger part) where the scene has them and
// it lies in [kMinBeta, kMaxBeta], else 1/2, the law of independent batches. A value within
// kAtEnd s of an end is at the end: no run length settles it. A claim whose error is not
// converged needs at least the summary's own needed time (runs/summaries.h).
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "pipeline/checks.h"
#include "pipeline/latex_numbers.h"
#include "pipeline/report_numbers.h"
#include "pipeline/run_data.h"

namespace knudsen::pipeline {

constexpr double kClaimSigmas = 3.0;
constexpr double kMinBeta = 0.2, kMaxBeta = 1.5, kAtEnd = 0.1;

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
  // The run behind an MD summary (NaN for other claims): its averaging time in all and the
  // summary's needed time (t0), and the exponent of its error's law in t.
  double averaged_t0 = NAN, needed_t0 = NAN, beta = 0.5;
  bool beta_measured = false;
};

// The averaging time that would settle a not-settled claim, in words for the table (LaTeX); ""
// for a settled claim or one with no law in t.
std::string settling_time(const Claim& c);

Verdict verdict(const Claim& c);

// A measured MD quantity: from the result's meta.observables summary when the run wrote one
// ({"value", "error", "converged"}), else from the profile (window mean or spread, with the
// blocking errors; converged when every visited bin reached its blocking plateau).
struct Observed {
  double value = 0, error = 0;
  bool converged = false;
  double averaged_t0 = NAN, needed_t0 = NAN;  // for a run's summary (Claim)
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
