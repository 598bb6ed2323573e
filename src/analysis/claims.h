#pragma once
// The paper's testable statements, each measured on this build's data and given a verdict by one
// stated rule, for the report's claims table and claims.json (docs/claims.md).
//
// A claim is a measured number v with its standard error s (0 for a number that is exact to
// round-off, such as a model's or a strict bound over a whole trace) and the interval [lo, hi]
// of values the paper's statement allows, its own stated precision included. A verdict is
// reached by the first of three routes that applies:
//   error     (s converged, or exact) with R = [v - 3s, v + 3s]: confirmed when R lies inside
//             [lo, hi], disagrees when it lies wholly outside, else not settled;
//   replicas  (s not converged; an MD number with each independent replica's own value): the
//             sign test. Every one of the R >= kMinReplicas values inside [lo, hi]: confirmed;
//             every one below lo, or every one above hi: disagrees. If the replicas' median sat
//             at an end, each outcome has probability <= 2^-R, so a false verdict has
//             probability <= 2^(1-R) <= kSignLevel, whatever the distribution's tails (it
//             tests the median of a replica's value; where rare states make that distribution
//             skewed, the median and the mean differ, which the tests of the rule measure);
//   through C (a model number that uses the fitted C, not converged): the model evaluated at
//             the C each replica allows, the jackknife pseudo-value C_j = R C - (R - 1) C_(-j)
//             (C_(-j) fitted with replica j left out, meta.fit.C_leave_one_out), and the same
//             sign test on those R values.
// A claim no route decides is not settled, with the time that would settle it. Qualitative
// statements ("narrows", "widens", "flat") are relative changes, and a change counts as one a
// reader of the paper's figure sees when it is at least kVisible: "narrows" allows
// (S' - S)/S <= -kVisible, "flat" allows |dT/T| < kVisible.
//
// How long a not-settled claim of an MD summary needs (settling): with the run's averaging
// time T (in all, over its replicas) and its error falling as s(t) = s (T/t)^beta, the range
// clears the interval's nearer end at distance D from v when 3 s(t) = D, at
// t = T (3 s / D)^(1/beta). beta is the exponent measured on the run's nested prefixes
// (knudsen convergence: the slope of the quoted error's larger part) where the scene has them and
// it lies in [kMinBeta, kMaxBeta], else 1/2, the law of independent batches. A value within
// kAtEnd s of an end is at the end: no run length settles it. A claim whose error is not
// converged needs at least the summary's own needed time (runs/summaries.h).
#include <cmath>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "analysis/checks.h"
#include "analysis/measures.h"
#include "analysis/run_data.h"
#include "analysis/tolerances.h"
#include "models/exact_solution.h"
#include "runs/gas_statistics.h"
#include "runs/jackknife.h"

namespace knudsen::analysis {

constexpr double kClaimSigmas = 3.0;
constexpr double kMinBeta = 0.2, kMaxBeta = 1.5, kAtEnd = 0.1;
constexpr double kSignLevel = 0.01;
constexpr int kMinReplicas = 8;  // the fewest R with 2^(1-R) <= kSignLevel
constexpr double kVisible = 0.1;

enum class Verdict { Confirmed, Disagrees, NotSettled };
const char* verdict_name(Verdict v);
enum class Route { Error, Replicas, ThroughC, None };
const char* route_name(Route r);  // "error", "replicas", "through C", "none"

// Why the error route cannot decide a row, said when nothing decides it (report/claims_text).
enum class Unsettled {
  None,
  FitAtBound,       // the fit of C ran to its bound: no C fits the MD profile
  CNotConverged,    // the fitted C is not converged (facts.fit_stem), nor is the S it was fitted on
  NoCWithinErrors,  // at no C does the model's density lie within the MD errors (one C)
  CAtGridEnd,       // an interval of C reaches the end of the scanned C (one C)
};

// The interval of C a density profile allows (CProfile) as a row's words state it.
struct CInterval {
  double lo = NAN, hi = NAN, least_chi2 = NAN, best_chi2 = NAN, fitted = NAN;
};

// What a row's words name beside its value (report/claims_text renders them): its scenes and
// the numbers of the measurement's own setting. NaN: the row does not name that number.
struct ClaimFacts {
  std::vector<std::string> stems;  // the data stems named, in the order the words name them
  int N = 0;                       // the row's system, where the words name it
  double e = NAN;
  double window_hi = NAN;                       // the dilute window 2 <= x <= window_hi
  Window boundary{NAN, NAN};                    // the boundary region
  double e_rough = NAN, e_sharp = NAN;          // a change from e_rough to e_sharp
  double width_rough = NAN, width_sharp = NAN;  // the widths it relates
  Window far{NAN, NAN};                         // the end of the dilute region (flat)
  double half_md = NAN;                         // the MD's half-density point (hybrid)
  double lnT_wall = NAN;                        // the closed form's ln T at the wall (vanish)
  std::string fit_stem;                         // the fit of C whose convergence is in question
  // one C: each scene's interval, the chi-square allowed, the first scene's other fits, the
  // model's half-density point on the second scene at its own C and at the first's, the MD's
  CInterval c_a, c_b;
  double chi2_allowed = NAN;
  std::vector<double> other_fits;
  std::pair<double, double> b_half{NAN, NAN};
  double b_half_md = NAN;
};

// One row of a claim: the paper's statement measured on one scene it speaks of (or on a pair of
// scenes, or a model). The rows of one statement share its `group`; the statement's verdict
// combines theirs (claim_verdicts). The statement, what is measured and the allowed interval in
// the report's words are report/claims_text's, made from `group`, `scene` and `facts`.
struct Claim {
  std::string key;    // group-scene (group alone for a claim of one row): the report's macros
  std::string group;  // the claim this row belongs to
  std::string scene;  // the row's scene, or "" for a claim of one row
  ClaimFacts facts;
  ToleranceSource source = ToleranceSource::PaperNumber;  // where the interval comes from
  std::string source_text;   // the paper's words quoted, or the scale (tolerances.h)
  std::string source_value;  // the scale's value in this row's scene, "" if none
  double value = 0, error = 0;
  bool converged = true;
  double lo = 0, hi = 0;
  int digits = 3;  // significant digits of the value in the table
  // The run behind an MD summary (NaN for other claims): its averaging time in all and the
  // summary's needed time (t0), and the exponent of its error's law in t.
  double averaged_t0 = NAN, needed_t0 = NAN, beta = 0.5;
  bool beta_measured = false;
  // The sign test's values: each independent replica's own measured number (route replicas),
  // or the model's number at each replica's C (route through C); empty: no such route.
  std::vector<double> replicas;
  bool through_c = false;
  Unsettled unsettled = Unsettled::None;  // why the error route cannot decide
  // The start of the MD runs the row is measured on (their meta.params.init: "cluster", the
  // packed start, or "homogeneous", the paper's), one per MD stem the row names in order; empty
  // for a row on models alone. A statement about the steady state holds for the start its runs
  // took; the report's section "From the paper's start" says which of them the other reaches.
  std::vector<std::string> starts;
};

// The averaging time that would settle a not-settled claim: none for a settled claim or one
// with no law in t; the summary's own needed time for an error not converged; none at all for
// a value at an end of its interval; else the time at which the range clears the nearer end.
struct Settling {
  enum class Kind { None, NeedsError, AtEnd, SettledBy };
  Kind kind = Kind::None;
  double t0 = NAN;  // NeedsError, SettledBy: the averaging time in all
};
Settling settling(const Claim& c);

// The sign test of the rule on R values: a verdict when every value is on one side of an end
// (or all inside) and R >= kMinReplicas, else NotSettled.
Verdict sign_test(const std::vector<double>& values, double lo, double hi);

struct Decision {
  Verdict verdict = Verdict::NotSettled;
  Route route = Route::None;
};
Decision decide(const Claim& c);
inline Verdict verdict(const Claim& c) {
  return decide(c).verdict;
}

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

// The replicas' C of a `hydro --fit` result: the jackknife pseudo-values R C - (R - 1) C_(-j),
// empty without meta.fit.C_leave_one_out.
std::vector<double> replica_cs(const ModelData& fit);
// The closed-form model of `m` (its scene and closure) at another C; nullopt for C <= 0, where
// the model has no cluster.
std::optional<models::ExactSolution> model_at(const ModelData& m, double C);
// f of the model of `m` at each replica's C of `fit` (NaN where that C is not positive): the
// values of the route through C.
std::vector<double> through_c(const ModelData& m, const ModelData& fit,
                              const std::function<double(const models::ExactSolution&)>& f);

// Each claim's rows, measured on one scene's data (the bands: tolerances.h). `records` are the
// run's replica records (runs::read_md_result), empty for no sign test.
Claim eq17_claim(const MdResult& m, const std::string& stem, const Observed& dilute_n);
Claim plateau_claim(const MdResult& m, const std::string& stem, const Observed& plateau_T);
Claim energy_loss_claim(const MdResult& m, const std::string& stem);
Claim one_rod_claim(const std::vector<runs::ReplicaRecord>& records, const std::string& stem);
Claim x_cm_bound_claim(const MdResult& trace, const std::string& stem);
Claim x_cm_closer_claim(const MdResult& rough, const MdResult& smooth, const std::string& a,
                        const std::string& b);
// "Narrows" on both halves of the transition: the width of the density's rise and of the
// temperature's fall (measures.h), from `rough` (the smaller e) to `sharp`, replicas paired.
std::vector<Claim> narrowing_claims(const MdResult& rough, const MdResult& sharp,
                                    const std::vector<runs::ReplicaRecord>& rough_records,
                                    const std::vector<runs::ReplicaRecord>& sharp_records,
                                    const std::string& a, const std::string& b);
// The model's density rise at the fitted C of `fit`, from `rough` to `sharp`.
Claim widening_claim(const ModelData& rough, const ModelData& sharp, const ModelData& fit);
Claim exchange_zero_claim(const MdResult& m, const std::string& stem);
Claim exchange_peak_claim(const MdResult& m, const std::string& stem);
std::vector<Claim> temperature_shape_claims(const MdResult& md,
                                            const std::vector<runs::ReplicaRecord>& records,
                                            const std::string& md_stem);
Claim linear_claim(const MdResult& md, const ModelData& h, const ModelData& fit,
                   const std::string& h_stem);
Claim hybrid_density_claim(const MdResult& m, const std::vector<runs::ReplicaRecord>& records,
                           const std::string& stem);
Claim vanishing_claim(const ModelData& h, const ModelData& fit, const std::string& stem);

// C as the density profile of one scene determines it: on a grid in log10 C the closed form's
// density averaged over the MD bins, its rms difference from the MD and its reduced chi-square
// against the MD's standard errors; the interval [lo, hi] of C at which that chi-square is at
// most chi2_allowed = 1 + kClaimSigmas sqrt(2/bins), the model within the MD errors (NaN ends
// when no C is).
constexpr double kLogCLow = 0.0, kLogCHigh = 7.0, kLogCStep = 0.05;
struct CProfile {
  std::vector<double> log10_C, rms, chi2_reduced;
  double best_rms = NAN, best_chi2 = NAN, least_chi2 = NAN, chi2_allowed = NAN;
  double lo = NAN, hi = NAN, fitted = NAN;
  bool at_grid_end = false;  // the interval reaches the grid's end: the density does not fix C
};
CProfile c_profile(const MdResult& md, const ModelData& fit);
// Where the closed form's density reaches one half (bisection in x̃ over the tube).
double model_half_point(const models::ExactSolution& sol);
// One C for two scenes: the gap in log10 C between their intervals, allowed <= 0 (they meet);
// not settled when either is empty. `other_fits`: the C of other fit choices on the first
// scene, whose spread is said beside it.
// `b_half`: the model's half-density point on scene b at b's fitted C and at a's, against the
// MD's (`b_half_md`): how much the density depends on C.
Claim one_c_claim(const CProfile& a, const CProfile& b, const std::string& sa,
                  const std::string& sb, const std::vector<double>& other_fits,
                  std::pair<double, double> b_half = {NAN, NAN}, double b_half_md = NAN);

// The claims the plan's "claims" section names data for (paper/checks.json), measured, each in
// every scene it speaks of.
std::vector<Claim> measure_claims(const nlohmann::json& plan, const DataLocation& where);

// One statement of the paper judged in every scene it speaks of: confirmed when every row is,
// disagrees when any row does (`disagreeing` names those rows' scenes), else not settled.
struct ClaimVerdict {
  std::string group;
  Verdict verdict = Verdict::NotSettled;
  std::vector<std::string> disagreeing, unsettled;  // the rows' scenes (or keys)
  int rows = 0;
};
std::vector<ClaimVerdict> claim_verdicts(const std::vector<Claim>& rows);

// The one-commuter state of an MD scene (runs::one_commuter) beside the unconditional values
// and the two predictions of the dilute density and footnote 27's temperature.
struct OneCommuterScene {
  std::string stem;
  runs::OneCommuter one;
  runs::HighFraction high;
  Observed n, T;  // the run's own dilute density and plateau temperature
  double eq17_free_length = NAN, centre_range = NAN, footnote27 = NAN;
  // The least and largest of the replicas' own dilute_n, when the run has replica records.
  bool has_replicas = false;
  double dilute_n_least = NAN, dilute_n_largest = NAN;
};
std::vector<OneCommuterScene> one_commuter_scenes(const DataLocation& where,
                                                  const std::vector<std::string>& md_scenes);

}  // namespace knudsen::analysis
