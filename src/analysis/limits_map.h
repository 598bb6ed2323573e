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

// Reads every point's files under `dir` (runs/<point>-<start>{-relax,-relaxation,}.json and the
// models runs/<point>-{hydro-fit,hydro-C,hybrid}.json) and makes the map; a file holding
// {"failed": message} (tools/or-failed.sh) is a run that could not be made, said so in the map
// (state "collapse" where the engine's watchdog stopped every start). A point whose key is the
// one `published` (a map, or null) holds is taken from it as it stands (source "release").
nlohmann::json limits_map(const runs::Sweep& s, const std::string& dir,
                          const nlohmann::json& published = nullptr);

// The boundaries along each N of the map's points, in N epsilon: where the k = 1 fraction (of
// the start the models use) falls or rises through one half, interpolated linearly in
// log N epsilon between the two bracketing points, and epsilon_crit, bracketed by the last
// fluidized point and the next one, which is not. Points without a run are skipped.
nlohmann::json map_boundaries(const nlohmann::json& points);

// The map's points counted by state, by how their runs stopped and what they cost. A point where
// a start failed (its packed start collapsed) is counted in `one_start` alone, since its state
// is that of one start.
struct MapTally {
  int points = 0, one_start = 0;
  int one_commuter = 0, several = 0, fluidized = 0, undecided = 0, failed = 0, collapse = 0;
  int from_release = 0, agree = 0;
  int by_target = 0, by_cap = 0;  // starts stopped by their target error, by the collision cap
  double cpu_seconds = 0;         // pilots and relaxations included
  // The averaging time a replica had (t0), lowest and highest: over the runs stopped by
  // max-duration, and over all runs at each N (NaN where there is none).
  std::pair<double, double> max_duration{std::numeric_limits<double>::quiet_NaN(),
                                         std::numeric_limits<double>::quiet_NaN()};
  std::map<long long, std::pair<double, double>> averaging_by_N;
  int left_out = 0;
};
MapTally map_tally(const nlohmann::json& map);

}  // namespace knudsen::analysis
