#pragma once
// One molecular-dynamics run as the md command performs it: an initial condition, a transient
// that is simulated and discarded, then the averaging period with the Recorder observing.
#include <cstdint>
#include <functional>
#include <string>

#include "engine/chain.h"
#include "observers/recorder.h"

namespace knudsen::runs {

struct MdConfig {
  engine::System system;
  std::string init = "cluster";  // cluster | homogeneous
  double transient = 0;          // simulated time units (not t0)
  double duration = 0;           // averaging time, simulated time units
  std::uint64_t seed = 1;
  double bin = 1;
  double trace_every = 0;  // simulated time units; 0: no trace
};

struct MdRun {
  engine::Chain chain;
  observers::Recorder recorder;
  engine::Counters at_start;  // the counters when averaging began
  double wall_seconds = 0;
  std::uint64_t collisions() const { return chain.counters().collisions - at_start.collisions; }
  std::uint64_t hot_wall_hits() const { return chain.counters().hot_wall_hits - at_start.hot_wall_hits; }
};

// Called now and then with the fraction done and the run so far.
using Progress = std::function<void(double fraction, const MdRun&)>;

MdRun run_md(const MdConfig& config, const Progress& progress = {});

}  // namespace knudsen::runs
