#pragma once
// A sweep: a base scene and axes over N, e (or N epsilon) and optionally L, expanded into one
// point scene per combination (the base with N, e and L replaced), each an ordinary md run of the
// pipeline from every start the sweep names (paper/sweep.mk). The file's keys are checked as a
// scene's are: an unknown key, a wrong kind or a value outside its range is a UsageError naming
// the key and the allowed values.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace knudsen::runs {

struct SweepPoint {
  std::string name;  // N187-Ne0.037, N20-e0.99, ...-L2000: the axes' values
  long long N = 0;
  double e = 0, L = 0;
  double axis_N_epsilon = 0;  // the axis value where the sweep gives N epsilon (0: it gives e)
  // N (1 - e^2): the axis value itself where there is one, so that names and maps carry it
  // without the round-off of the square root.
  double N_epsilon() const {
    return axis_N_epsilon > 0 ? axis_N_epsilon : static_cast<double>(N) * (1 - e * e);
  }
};

// A kind of run's length: at least `duration` and at most `max_duration` t0, and about
// `max_collisions` collisions (transient included) between them, the rate taken from the run
// before it (tools/sweep-durations.sh); the averaging runs also stop at their target error.
struct SweepRuns {
  double duration = 0, max_duration = 0, max_collisions = 0;
  double target_error = 0;  // 0: none (the relaxation runs)
  std::string observable;
  std::string flags() const;
};

struct Sweep {
  std::string name, path, base;       // base: a scene of the scenes directory, by name
  nlohmann::json base_scene;          // its keys, which every point inherits
  std::vector<SweepPoint> points;     // in the order of the axes, N outermost
  std::vector<std::string> left_out;  // combinations without a valid e (epsilon >= 1), why
  std::vector<std::string> starts;
  long long replicas = 0;
  SweepRuns relaxation, averaging;
};

// Reads and checks the sweep file; `scenes` is the directory of the base scene.
Sweep read_sweep(const std::string& path, const std::string& scenes);

// The scene file of a point: the base's keys with N, e, L and replicas replaced and a comment
// naming the sweep.
nlohmann::json point_scene(const Sweep& s, const SweepPoint& p);

// Everything a point's runs depend on (its scene, the starts and the flags) as text, and its
// hash (FNV-1a, 16 hex digits): the key under which a published point is reused.
std::string point_key_text(const Sweep& s, const SweepPoint& p);
std::string point_key(const Sweep& s, const SweepPoint& p);

// The points of `s` whose key is the one a published map (knudsen map's output) holds.
std::vector<std::string> published_points(const Sweep& s, const nlohmann::json& published);

// Writes <dir>/points/<point>.json, <dir>/keys/<point>.txt (point_key_text) and
// <dir>/keys/<point>-relax.txt (the scene and the relaxation's flags, all its relaxation runs
// depend on),
// each only where its contents change, and <dir>/points.mk, the make variables of the sweep:
// the points taken from `published` (a map, or null) apart from those to run.
void write_expansion(const Sweep& s, const std::string& dir,
                     const nlohmann::json& published = nullptr);

}  // namespace knudsen::runs
