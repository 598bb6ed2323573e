#pragma once
// One replica of a molecular-dynamics run: an initial condition, a transient that is simulated
// and discarded, then the averaging period with the Recorder observing. Replicas of one run
// differ only in their seeds, derived from the run's seed and the replica's index.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "engine/chain.h"
#include "observers/recorder.h"
#include "runs/interruption.h"

namespace knudsen::runs {

struct MdConfig {
  engine::System system;
  std::string init = "cluster";  // cluster | homogeneous
  double transient = 0;          // simulated time units (not t0)
  double duration = 0;           // averaging time of the first (or only) round, time units
  std::uint64_t seed = 1;
  double bin = 1;
  double trace_every = 0;                     // time units; 0: no trace
  unsigned observe = observers::kObserveAll;  // observers::Observe bits
  double tc = 0;                              // TC model time (0: off), time units
  double snapshot_every = 0;  // time units; 0: exact time averages, else the paper's snapshots
  // Total simulated times (from the initial condition, time units), ascending, at which each
  // replica records its configuration; they may fall in the transient or the averaging.
  std::vector<double> snapshot_at;
};

// The rods' centres (length units) and velocities at one total simulated time.
struct Configuration {
  double t = 0;
  std::vector<double> x, v;
};

// Replica 0 runs with the seed itself, so one replica is the plain run of that seed; the others
// get well-separated seeds by a SplitMix64 step over (seed, index).
std::uint64_t replica_seed(std::uint64_t seed, int index);

class Replica {
 public:
  Replica(const MdConfig& config, int index);

  // Called by the thread running the replica after each slice.
  using Progress = std::function<void(const Replica&)>;

  // Both throw Interrupted (runs/interruption.h) between two events once a stop is requested,
  // leaving a state that save() can store and a resumed run continues.
  void run_transient(const Progress& progress = {});
  // Averages until `averaging` time units after the transient (the end of a batch).
  void advance_to(double averaging, const Progress& progress = {});

  int index;
  std::uint64_t seed;
  engine::Chain chain;
  observers::Recorder recorder;
  engine::Counters at_start;                  // the counters when averaging began
  std::vector<Configuration> configurations;  // at MdConfig::snapshot_at, those passed so far
  double cpu_seconds = 0;                     // the transient's and the averaging's
  double cpu_seconds_transient = 0;           // the transient's alone
  // chain.fingerprint() when the transient ended, before any averaging.
  std::uint64_t fingerprint_transient = 0;

  bool transient_done = false;  // run_transient() returns at once when set (a resumed replica)
  // Set by the ensemble when the replica has ended its run before the others (its answer in
  // hand): it advances no further, also when the run is resumed.
  bool finished = false;

  // Checkpoints: everything above but the seeds, bit-exact, and the CPU seconds spent up to the
  // last slice; load() needs a replica constructed from the same config and index.
  void save(StateWriter& out) const;
  void load(StateReader& in);

  std::uint64_t collisions() const { return chain.counters().collisions - at_start.collisions; }
  std::uint64_t hot_wall_hits() const {
    return chain.counters().hot_wall_hits - at_start.hot_wall_hits;
  }

 private:
  // Runs the chain to total time t, stopping on the way at each requested configuration time.
  // Stopping adds no event and flushes nothing into the observer, so the trajectory and the
  // averages are the same bits as without configurations.
  template <class Observer>
  void run_to(double t, Observer& obs) {
    while (configurations.size() < snapshot_at_.size() &&
           snapshot_at_[configurations.size()] <= t) {
      run_until_stopped(snapshot_at_[configurations.size()], obs);
      Configuration c{chain.time(), {}, {}};
      for (int i = 0; i < chain.size(); ++i) {
        c.x.push_back(chain.centre(i));
        c.v.push_back(chain.velocity(i));
      }
      configurations.push_back(std::move(c));
    }
    run_until_stopped(t, obs);
  }
  // Runs the chain to total time t, throwing Interrupted between two events once a stop is
  // requested. Where a run pauses between events does not change its trajectory.
  template <class Observer>
  void run_until_stopped(double t, Observer& obs) {
    constexpr std::uint64_t kEventsBetweenLooks = 1 << 16;  // a few milliseconds of work
    do {
      throw_if_stop_requested();
    } while (chain.run_events(kEventsBetweenLooks, t, obs) == kEventsBetweenLooks);
  }
  double transient_;
  std::vector<double> snapshot_at_;
  unsigned observe_;
};

// A single replica run for its whole duration (the md command with one replica).
Replica run_md(const MdConfig& config, int index = 0);

}  // namespace knudsen::runs
