#pragma once
// The observer of a production run: binned profiles in batches, the centre of mass of rods
// 1..N-1 (the cluster, in the paper's numbering 2..N) at a fixed interval, the cluster's
// expansions (observers/expansions.h), the number of rods in the gas (observers/gas_count.h) and
// the state of the rods (observers/cluster_state.h), both sampled at the gas count's interval.
//
// The profiles are exact time averages over every free flight, or, with a snapshot interval
// (the paper's protocol, kept for comparison), the rods' positions and velocities sampled at
// that interval, each snapshot standing for the interval's time. Either way the exchanged
// energy counts every collision.
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "common/state_io.h"
#include "observers/cluster_state.h"
#include "observers/exact_profile.h"
#include "observers/expansions.h"
#include "observers/gas_count.h"

namespace knudsen::observers {

// What a run observes (md's "observe"): the profile sums (n, T, u), the exchanged energy E_exch
// and the x_CM trace, as bits.
enum Observe : unsigned { kProfile = 1, kExchange = 2, kTrace = 4, kObserveAll = 7 };

class Recorder {
 public:
  // Times are total simulated times; the first batch and trace sample start at `start`.
  Recorder(double length, double bin_width, double batch_length, double trace_every, double start,
           double snapshot_every = 0, ExpansionRecorder expansion_recorder = {},
           GasCount gas_count = {}, ClusterState cluster_state = {})
      : profile(length, bin_width, batch_length),
        expansions(std::move(expansion_recorder)),
        gas(std::move(gas_count)),
        state(std::move(cluster_state)),
        start_(start),
        trace_every_(trace_every),
        snapshot_every_(snapshot_every),
        flights_(snapshot_every == 0),
        next_trace_(trace_every > 0 ? start : kNone),
        next_snapshot_(snapshot_every > 0 ? start + snapshot_every : kNone) {
    schedule();
  }

  ExactProfile profile;
  ExpansionRecorder expansions;
  GasCount gas;
  ClusterState state;
  std::vector<double> trace_t, trace_x_cm;

  double next_stop() const { return next_stop_; }
  // A stop that is only a gas sample reads the gaps, which are always current: it needs no flush
  // of the rods' flights, so the profile's segments, and its bits, are those of a run without the
  // gas count, and a sample costs a scan of the gaps only.
  bool flush_at_stop() const {
    return std::min(next_batch_, std::min(next_trace_, next_snapshot_)) <= next_stop_;
  }
  // The total time at which batch b (counted from 1) of the current batch length ends.
  double batch_end(long long b) const { return start_ + b * profile.batch_length(); }
  // Whether free flights go into the profile (no snapshots): the event loop observing the
  // profile is compiled only for a recorder that says so.
  bool flights() const { return flights_; }
  void segment(int i, double x_a, double x_b, double dt, double v) {
    if (flights_) {
      segment_into<true>(i, x_a, x_b, dt, v);
    } else {
      segment_into<false>(i, x_a, x_b, dt, v);
    }
  }
  // A free flight into the profile (with kProfileOn) and into the expansions (always).
  template <bool kProfileOn>
  void segment_into(int i, double x_a, double x_b, double dt, double v) {
    if constexpr (kProfileOn) profile.add_flight(i, x_a, x_b, dt, v);
    if (ExpansionRecorder::follows(i)) expansions.segment(i, x_a, x_b, dt, v);
  }
  void exchange(double x, double dE) { profile.add_exchange(x, dE); }

  // The profile, the trace, the snapshots and the schedule, for checkpoints; load() needs a
  // recorder constructed with the same arguments.
  void save(StateWriter& out) const {
    profile.save(out);
    expansions.save(out);
    gas.save(out);
    state.save(out);
    out.f64s(trace_t);
    out.f64s(trace_x_cm);
    out.f64(next_trace_);
    out.i64(trace_count_);
    out.f64(next_snapshot_);
    out.i64(snapshot_count_);
    out.f64(next_batch_);
    out.f64(next_stop_);
  }
  void load(StateReader& in) {
    profile.load(in);
    expansions.load(in);
    gas.load(in);
    state.load(in);
    trace_t = in.f64s(StateReader::npos);
    trace_x_cm = in.f64s(trace_t.size());
    next_trace_ = in.f64();
    trace_count_ = in.i64();
    next_snapshot_ = in.f64();
    snapshot_count_ = in.i64();
    next_batch_ = in.f64();
    next_stop_ = in.f64();
  }

  // The recorder as the engine sees it with only the parts in kMask observed: the event loop is
  // compiled for each combination, so a part that is off costs nothing. (The trace is a
  // schedule of stops and is switched off by its interval.) kProfile only with flights().
  template <unsigned kMask>
  struct Observing {
    Recorder& rec;
    double next_stop() const { return rec.next_stop(); }
    bool flush_at_stop() const { return rec.flush_at_stop(); }
    template <class Chain>
    void stop(const Chain& chain) {
      rec.stop(chain);
    }
    void segment(int i, double x_a, double x_b, double dt, double v) {
      rec.segment_into<(kMask & kProfile) != 0>(i, x_a, x_b, dt, v);
    }
    void exchange(double x, double dE) {
      if constexpr ((kMask & kExchange) != 0) rec.exchange(x, dE);
    }
    // The engine's inline path (engine::NullObserver): a flight of a rod the expansions do not
    // follow that stays in its profile bin.
    bool inline_flight(int i, double x_b) const {
      if (ExpansionRecorder::follows(i)) return false;
      if constexpr ((kMask & kProfile) != 0) return rec.profile.in_bin(i, x_b);
      return true;
    }
    void inline_segment(int i, double dt, double v) {
      if constexpr ((kMask & kProfile) != 0) rec.profile.add_in_bin(i, dt, v);
    }
  };

  template <class Chain>
  void stop(const Chain& chain) {
    const double now = chain.time();
    if (now >= next_snapshot_) {  // before a batch that ends now is closed: it belongs there
      for (int i = 0; i < chain.size(); ++i)
        profile.add_point(chain.centre(i), chain.velocity(i), snapshot_every_);
      ++snapshot_count_;
      next_snapshot_ = start_ + (snapshot_count_ + 1) * snapshot_every_;
    }
    if (now >= next_batch_) profile.close_batch();
    if (now >= next_trace_) {
      if (chain.size() > 1) {
        trace_t.push_back(now);
        trace_x_cm.push_back(chain.sum_centres(1) / (chain.size() - 1));
      }
      ++trace_count_;
      next_trace_ = start_ + trace_count_ * trace_every_;
    }
    if (now >= next_gas()) {
      gas.sample(chain);
      if (state.enabled()) state.sample(chain, gas.k());
    }
    schedule();
  }

 private:
  static constexpr double kNone = std::numeric_limits<double>::infinity();
  void schedule() {
    // Batch ends are counted from the start so that they do not drift by round-off.
    next_batch_ = batch_end(profile.batch_count() + 1);
    next_stop_ = std::min(std::min(next_batch_, next_gas()), std::min(next_trace_, next_snapshot_));
  }
  // Sample times are counted from the start, like the batch ends.
  double next_gas() const {
    return gas.enabled() ? start_ + (gas.samples() + 1) * gas.interval() : kNone;
  }
  double start_, trace_every_, snapshot_every_;
  bool flights_;  // the profile from free flights, not snapshots
  double next_trace_, next_snapshot_;
  long long trace_count_ = 0, snapshot_count_ = 0;
  double next_batch_ = kNone, next_stop_ = kNone;
};

}  // namespace knudsen::observers
