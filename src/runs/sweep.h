#pragma once
// A sweep: a base scene and axes over N, e (or N epsilon) and optionally L, expanded into one
// point scene per combination (the base with N, e and L replaced), each an ordinary md run of the
// pipeline from every start the sweep names (paper/sweep.mk). The file's keys are checked as a
// scene's are: an unknown key, a wrong kind or a value outside its range is a UsageError naming
// the key and the allowed values.
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace knudsen::runs {

struct SweepPoint {
  std::string name;  // N187-Ne0.037, N20-e0.99, ...-L2000: the axes' values
  long long N = 0;
  double e = 0, L = 0;
  double axis_N_epsilon = 0;  // the axis value where the sweep gives N epsilon (0: it gives e)
  // A scene of the release (results/paper/data/<release>-paper.json.gz) whose run, from the
  // packed start, is this point's packed start ("" where the point runs its own).
  std::string release;
  // N (1 - e^2): the axis value itself where there is one, so that names and maps carry it
  // without the round-off of the square root.
  double N_epsilon() const {
    return axis_N_epsilon > 0 ? axis_N_epsilon : static_cast<double>(N) * (1 - e * e);
  }
};

// The one run of a start, a first-passage run (docs/sweeps.md): rounds doubling from `duration`
// t0 up to `max_duration` t0, ended before the round that would take its collisions past
// `max_collisions` (md --max-collisions), and, where `after_clustering` > 0 (the homogeneous
// start), once every replica has clustered for good and averaged that many t0 beyond
// (md --after-clustering). The budget is in collisions and t0, never in CPU seconds, so that the
// bits do not depend on the machine.
struct SweepRuns {
  double duration = 0, max_duration = 0, max_collisions = 0;
  double after_clustering = 0;  // 0: none (the packed start runs to its budget)
  std::string why;              // the reason for a budget other than the sweep's default
  std::string flags() const;
};

// A budget other than the default, for the points of one N (optionally only those of the given
// N epsilon, and one start), with the reason the sweep file gives for it.
struct SweepBudget {
  long long N = 0;
  std::vector<double> N_epsilon;  // empty: every point of that N
  std::string start;              // "" for both
  nlohmann::json keys;
  std::string why;
};

struct Sweep {
  std::string name, path, base;       // base: a scene of the scenes directory, by name
  nlohmann::json base_scene;          // its keys, which every point inherits
  std::vector<SweepPoint> points;     // in the order of the axes, N outermost
  std::vector<std::string> left_out;  // combinations without a valid e (epsilon >= 1), why
  std::vector<std::string> starts;
  long long replicas = 0;
  std::map<std::string, SweepRuns> passage;  // the default run of each start
  std::vector<SweepBudget> budgets;          // in the order of the file; the last that fits wins
};

// The run of point `p` from `start`: the start's default with the budgets for p's N applied.
SweepRuns runs_for(const Sweep& s, const SweepPoint& p, const std::string& start);

// Reads and checks the sweep file; `scenes` is the directory of the base scene.
Sweep read_sweep(const std::string& path, const std::string& scenes);

// The scene file of a point: the base's keys with N, e, L and replicas replaced and a comment
// naming the sweep.
nlohmann::json point_scene(const Sweep& s, const SweepPoint& p);

// Everything a point's runs depend on (its scene, the starts, each start's flags and the release
// run its packed start takes) as text, and its hash (FNV-1a, 16 hex digits): the key under which
// a published point is reused.
std::string point_key_text(const Sweep& s, const SweepPoint& p);
std::string point_key(const Sweep& s, const SweepPoint& p);

// The points of `s` whose key is the one a published map (knudsen map's output) holds.
std::vector<std::string> published_points(const Sweep& s, const nlohmann::json& published);

// Writes <dir>/points/<point>.json and <dir>/keys/<point>.txt (point_key_text), each only where
// its contents change, <dir>/points.mk, the make variables of the sweep: the points taken from
// `published` (a map, or null) apart from those to run, each start's md flags
// (SWEEP_FLAGS_<point>_<start>) and release run (SWEEP_RELEASE_<point>), and <dir>/plan.txt,
// the collisions each run to make may take at most (make sweep-plan).
void write_expansion(const Sweep& s, const std::string& dir,
                     const nlohmann::json& published = nullptr);

}  // namespace knudsen::runs
