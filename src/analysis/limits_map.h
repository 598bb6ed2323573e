#pragma once
// The map of a sweep (runs/sweep.h): what every point measured from each start, whether the
// starts agree, the point's state, how far the models miss it, and the boundaries located from
// the points (docs/sweeps.md); report/limits_numbers.h writes it for the report's "Beyond the
// paper". The map is a JSON value because a published map is read back and judged again point by
// point (limits_map's `published`). Every error is the run's own: the summaries'
// (runs/summaries.h) for the window quantities, the replicas' standard error
// (runs/standard_error.h) for the time fractions, Poisson for episode counts.
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "runs/ensemble.h"
#include "runs/first_passage.h"
#include "runs/sweep.h"

namespace knudsen::analysis {

// The one criterion of a point's state, from the run of one start, read from the digest of its
// run (so that a published point is judged by it without its profiles):
//   fluidized        the dilute window (runs/observables.h) holds more rods than the commuter
//                    by an excess, (n / n_K - 1) rods spread over the free length, above
//                    2 kSlack (N - 1): rods spread evenly over [0, x1] lie x1 / 2 on average from
//                    their packed places, so that many put the N - 1 rods' mean distance from
//                    theirs beyond kSlack x1, the slack of the one-commuter state read from the
//                    configuration (observers/cluster_state.h). A dense homogeneous gas has no gap
//                    wider than the gas count's threshold, so k = 1 alone cannot see it;
//   one commuter     otherwise, if at least half the time one rod alone is in the gas (k = 1);
//   several          otherwise;
// "collapse" where every start was stopped by inelastic collapse, "undecided" where the starts
// disagree.
inline constexpr double kOneCommuterShare = 0.5;
std::string state_of(double dilute_excess, double k1, int N);
// Two starts agree when they give the same state and their k = 1 fractions differ by at most
// three combined errors or kStartsDiffer, whichever is larger.
inline constexpr double kStartsDiffer = 0.05;

// --- The point's verdict by first-passage times (issue 39, "A map that decides by the same
// times").
//
// Each start runs once (docs/sweeps.md) with the state of the rods read from the configuration
// (observers/cluster_state.h: one commuter, or not, changed "for good" after
// ClusterState::kPersist t0 of windows of one kind). A start's question:
//   homogeneous  does it reach one commuter? its clustering time tau_c per replica, seen or
//                censored at the end of the replica's run;
//   cluster      does the packed state last? its escape time tau_m per replica (from the start
//                of the run; a replica that never was one commuter for good escaped at its first
//                change for good to another state, and is censored at its run's end where it
//                had none, a run shorter than kPersist), seen or censored. A packed start
//                taken from a run without state records (the release's) counts, replica by
//                replica, as lasting its whole run where k = 1 held at least
//                kOneCommuterShare of its time (the gas count alone: the map's older rule),
//                and as escaped at 0 otherwise.
// Over the replicas, the median by Kaplan-Meier with its Brookmeyer-Crowley interval, or the
// lower bound it exceeds (runs/first_passage.h). A start *changed* when its median passage is
// known (at least half of its replicas passed), and *persists* otherwise, for at least the lower
// bound. Its *relaxation time* is how long its own state took to be established for good:
// the median start of its first change for good, plus kPersist (the windows that confirm it).
struct StartPassage {
  std::string start;  // cluster or homogeneous
  bool collapsed = false;
  std::string failed;  // the run's failure, where it could not be made
  int replicas = 0;
  runs::MedianPassage passage;  // tau_c (homogeneous) or tau_m (cluster)
  double relaxation_t0 = 0;
  // The state the replicas were in at their last sample, the most common one
  // (observers::rod_state_name), and the time fractions in each state over the run.
  std::string last_state;
  std::map<std::string, double> time_fraction;
  bool changed() const { return passage.known; }
  double persistence() const { return passage.known ? 0 : passage.lower_bound; }
};
StartPassage start_passage(const std::vector<runs::ReplicaRecord>& records,
                           const std::string& start);

// A point's verdict from both starts (point_verdict), one of
//   "one steady state"   both starts end in the same state: the homogeneous start clustered and
//                        the packed start persists (state "one commuter"; tau_c with its
//                        interval, and the packed persistence's lower bound), or the packed
//                        start escaped and the homogeneous one persists outside the
//                        one-commuter state (its state: the homogeneous start's last state;
//                        tau_m, and the homogeneous persistence's lower bound);
//                        The start that persists must have been watched at least as long as
//                        the other took to change (its lower bound at least the other's
//                        median), or the point is undetermined;
//   "coexisting states"  both persist, each for at least kCoexist times the other's relaxation
//                        time (the persistence given);
//   "collapse"           a start was stopped by inelastic collapse (tools/or-failed.sh);
//   "undetermined"       otherwise: both persist, one of them not long enough, or both changed
//                        (the states alternate); both lower bounds or times are given.
// A dense homogeneous gas is never one commuter: only the configuration's state decides, and a
// gas is not packed (delta > ClusterState::kSlack x1) however long the gas count's k = 1 holds.
// kCoexist = 10: a state that outlives ten relaxations of the other start is not on its way to
// it at the rate the other start's own state formed (the "stated multiple").
inline constexpr double kCoexist = 10;
struct PointVerdict {
  std::string verdict;  // one steady state, coexisting states, collapse, undetermined
  std::string state;    // one commuter, gas beside a cluster, dense fluid, dilute fluid,
                        // coexisting, collapse, undetermined
  std::string why;
};
PointVerdict point_verdict(const StartPassage& homogeneous, const StartPassage& packed);

// The edge where tau_c diverges along one N: 1/tau_c = a (N epsilon - x_c), the clustering rate
// vanishing linearly at x_c = N epsilon_crit (tau_c ~ (N epsilon - x_c)^-1), fitted by least
// squares in log tau_c (tau_c spans decades) over x_c in [0, the lowest N epsilon), to the (at
// most kFitPoints) lowest-N-epsilon points whose homogeneous start clustered with a median tau_c
// of at least ClusterState::kWindow (a faster one is not resolved). x_c = 0 means no edge above
// zero: tau_c ~ 1/(N epsilon). `x_c` and `a` are NaN with fewer than two such points.
inline constexpr int kFitPoints = 3;
struct ClusteringFit {
  int points = 0;
  double a = std::numeric_limits<double>::quiet_NaN();
  double x_c = std::numeric_limits<double>::quiet_NaN();
};
ClusteringFit fit_clustering_rate(const std::vector<std::pair<double, double>>& ne_tau);

// Reads every point's files under `dir` (runs/<point>-<start>{-relax,-relaxation,}.json and the
// models runs/<point>-{hydro-fit,hydro-C,hybrid}.json) and makes the map; a file holding
// {"failed": message} (tools/or-failed.sh) is a run that could not be made, said so in the map
// (state "collapse" where the engine's watchdog stopped every start). A point whose key is the
// one `published` (a map, or null) holds is taken from it as it stands (source "release").
nlohmann::json limits_map(const runs::Sweep& s, const std::string& dir,
                          const nlohmann::json& published = nullptr);

// The boundaries along each N of the map's points, in N epsilon: where the k = 1 fraction (of
// each start) falls or rises through one half, interpolated linearly in log N epsilon between
// the two bracketing points; epsilon_crit, bracketed by decided points only and fitted
// (fit_clustering_rate); and the coexisting and undetermined points. Points without a run are
// skipped.
nlohmann::json map_boundaries(const nlohmann::json& points);

// The map's points counted by state (several: gas beside a cluster; fluidized: a dense or dilute
// fluid; undecided: coexisting or undetermined), by how their runs stopped and what they cost.
// `one_start`: the points where one start failed (the point is "collapse").
struct MapTally {
  int points = 0, one_start = 0;
  int one_commuter = 0, several = 0, fluidized = 0, undecided = 0, failed = 0, collapse = 0;
  int coexisting = 0, undetermined = 0;
  int from_release = 0, agree = 0;  // agree: one steady state
  int by_target = 0, by_cap = 0;    // starts whose every replica clustered, stopped by the cap
  double cpu_seconds = 0;           // pilots and relaxations included
  // The averaging time a replica had (t0), lowest and highest: over the runs stopped by
  // max-duration, and over all runs at each N (NaN where there is none).
  std::pair<double, double> max_duration{std::numeric_limits<double>::quiet_NaN(),
                                         std::numeric_limits<double>::quiet_NaN()};
  std::map<long long, std::pair<double, double>> averaging_by_N;
  int left_out = 0;
};
MapTally map_tally(const nlohmann::json& map);

}  // namespace knudsen::analysis
