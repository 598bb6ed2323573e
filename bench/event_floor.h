#pragma once
// The floor of an event: the least work one collision needs, measured apart from the engine.
// A collision changes three gaps (its own and its two neighbours: value, time of update, rate of
// change, time of the next contact) and the next event must then be found; nothing else is done
// here (no positions, no observer, no counters, no watchdog). The queue that finds the next
// event is a parameter:
//   - ReplayQueue knows the answer: it replays the slots a previous run took, so finding the
//     next event costs one load. Its run is the same dynamics, bit for bit, as the run recorded.
//     WaitingReplayQueue also knows it, but only once the previous event's times are made.
//   - any queue of the engine's interface (set, settle, min_slot, min_time).
#include <bit>
#include <cstdint>
#include <limits>
#include <vector>

#include "engine/collision_rule.h"
#include "engine/contact_time.h"
#include "engine/hot_wall.h"

namespace knudsen::bench {

constexpr double kNever = std::numeric_limits<double>::infinity();

// Replays a recorded sequence of slots; stores the event times it is given. With kWait the next
// slot is made to depend on the last time stored (by a bit that is always zero), as it does in
// any real queue: the processor then cannot start an event before the previous one has made its
// new times, and the run measures the latency of the physics alone.
template <bool kWait>
class Replay {
 public:
  Replay(int slots, const std::vector<std::int32_t>& order)
      : time_(static_cast<std::size_t>(slots), kNever), order_(order) {}
  void set(int slot, double t) {
    time_[slot] = t;
    last_ = t;
  }
  void settle(int, int) {
    ++at_;
    if constexpr (kWait) sign_ = static_cast<int>(std::bit_cast<std::uint64_t>(last_) >> 63);
  }
  void rebuild() {}
  int min_slot() const { return order_[at_] ^ sign_; }
  double min_time() const { return time_[min_slot()]; }

 private:
  std::vector<double> time_;
  const std::vector<std::int32_t>& order_;
  std::size_t at_ = 0;
  double last_ = 0;  // event times are never negative: its sign bit is 0
  int sign_ = 0;
};
using ReplayQueue = Replay<false>;
using WaitingReplayQueue = Replay<true>;

struct Gap {
  double g, t, rate;  // value at time t, rate of change
};

// N rods as N + 1 gaps (hot wall, pairs, right wall), each with one record.
template <class Queue>
class FloorChain {
 public:
  static constexpr double kEpoch = 2048.0;

  FloorChain(int N, double e, std::uint64_t seed, Queue queue)
      : N_(N), e_(e), v_(N, 0.0), gap_(N + 1), q_(std::move(queue)), rng_(seed) {}

  // One rod leaving the hot wall towards the others, packed at rest against the right wall.
  void init_cluster(double free_length) {
    v_[0] = engine::sample_hot_wall_speed(rng_, 1.0);
    gap_[0] = {0.0, 0.0, v_[0]};
    gap_[1] = {free_length, 0.0, -v_[0]};
    for (int k = 0; k <= N_; ++k) {
      if (k > 1) gap_[k] = {0.0, 0.0, 0.0};
      q_.set(k, when(k));
    }
    q_.rebuild();
  }

  // Copies the dynamical state of another chain (to replay what it is about to do).
  template <class Other>
  void copy_state(const Other& o) {
    v_ = o.v_;
    gap_ = o.gap_;
    now_ = o.now_;
    rng_ = o.rng_;
    for (int k = 0; k <= N_; ++k) q_.set(k, when(k));
    q_.rebuild();
  }

  // Runs `events` events; records the slots when `order` is given.
  void run(std::uint64_t events, std::vector<std::int32_t>* order = nullptr) {
    for (std::uint64_t n = 0; n < events; ++n) {
      const int k = q_.min_slot();
      if (order) order->push_back(k);
      double t = q_.min_time();
      if (t >= kEpoch) {
        new_epoch();
        t = q_.min_time();
      }
      now_ = t > now_ ? t : now_;
      const int lo = k > 0 ? k - 1 : 0, hi = k < N_ ? k + 1 : N_;
      if constexpr (requires { q_.exclude(lo, hi); }) {
        const auto excluded = q_.exclude(lo, hi);
        collide(k);
        q_.settle(excluded);
      } else {
        collide(k);
        q_.settle(lo, hi);
      }
    }
  }

  double now() const { return base_ + now_; }
  const Queue& queue() const { return q_; }
  double velocity(int i) const { return v_[i]; }

 private:
  template <class>
  friend class FloorChain;
  // The event of slot k: new velocities and the three gaps, not yet the queue's minimum.
  void collide(int k) {
    if (k == 0) {
      v_[0] = engine::sample_hot_wall_speed(rng_, 1.0);
      reset(0, v_[0]);
      refresh(1, N_ > 1 ? v_[1] - v_[0] : -v_[0]);
    } else if (k == N_) {
      v_[N_ - 1] = -v_[N_ - 1];
      reset(N_, -v_[N_ - 1]);
      refresh(N_ - 1, N_ > 1 ? v_[N_ - 1] - v_[N_ - 2] : v_[0]);
    } else {
      const engine::PairVelocities out = engine::collide(v_[k - 1], v_[k], e_);
      v_[k - 1] = out.left;
      v_[k] = out.right;
      reset(k, out.right - out.left);
      refresh(k - 1, k == 1 ? out.left : out.left - v_[k - 2]);
      refresh(k + 1, k + 1 == N_ ? -out.right : v_[k + 1] - out.right);
    }
  }
  double when(int k) const {
    const Gap& a = gap_[k];
    return engine::contact_time(a.g, a.t, a.rate);
  }
  void reset(int k, double rate) {  // gap k closed now: it opens at `rate`
    gap_[k] = {0.0, now_, rate};
    q_.set(k, kNever);
  }
  void refresh(int k, double rate) {
    Gap& a = gap_[k];
    const double g = a.g + a.rate * (now_ - a.t);
    a = {g > 0 ? g : 0.0, now_, rate};
    q_.set(k, when(k));
  }
  void new_epoch() {  // rare: keeps event times small, as the engine does
    for (Gap& a : gap_) {
      const double g = a.g + a.rate * (now_ - a.t);
      a = {g > 0 ? g : 0.0, 0.0, a.rate};
    }
    base_ += now_;
    now_ = 0;
    for (int k = 0; k <= N_; ++k) q_.set(k, when(k));
    q_.rebuild();
  }

  int N_;
  double e_;
  std::vector<double> v_;
  std::vector<Gap> gap_;
  Queue q_;
  engine::Rng rng_;
  double now_ = 0, base_ = 0;
};

}  // namespace knudsen::bench
