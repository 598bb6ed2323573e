#pragma once
// The map of a sweep (pipeline/sweep.h): what every point measured from each start, whether the
// starts agree, the point's state, how far the models miss it, and the boundaries located from
// the points (report, "Beyond the paper"; docs/sweeps.md). Every error is the run's own: the
// summaries' (runs/summaries.h) for the window quantities, the replicas' scatter over
// sqrt(replicas) for the time fractions (as runs::high_fraction), Poisson for episode counts.
#include <nlohmann/json.hpp>
#include <string>

#include "observers/cluster_state.h"
#include "pipeline/sweep.h"
#include "report/latex_numbers.h"

namespace knudsen::pipeline {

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
nlohmann::json limits_map(const Sweep& s, const std::string& dir,
                          const nlohmann::json& published = nullptr);

// The boundaries along each N of the map's points, in N epsilon: where the k = 1 fraction (of
// the start the models use) falls or rises through one half, interpolated linearly in
// log N epsilon between the two bracketing points, and epsilon_crit, bracketed by the last
// fluidized point and the next one, which is not. Points without a run are skipped.
nlohmann::json map_boundaries(const nlohmann::json& points);

// The map's table for gnuplot, one row a point (columns in its header), and the boundaries.
std::string map_table(const nlohmann::json& map);
std::string boundary_table(const nlohmann::json& map);

// The report's sentences' numbers, under the stem `stem`.
void map_numbers(const nlohmann::json& map, const std::string& stem, LatexNumbers& out);

}  // namespace knudsen::pipeline
