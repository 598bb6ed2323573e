#pragma once
// The event-driven engine: a chain of N rods between a hot wall (left) and an elastic wall
// (right).
//
// How the state is stored, and why. Rods cannot pass each other, so rod i (0-based, centre x_i)
// is mapped onto a point particle y_i = x_i - d/2 - i d of a point gas in [0, L - N d]. The
// dynamics is not kept in these positions but in the N + 1 gaps between consecutive points and
// the walls: g_0 = y_0, g_k = y_k - y_{k-1}, g_N = (L - N d) - y_{N-1}. In a close-packed cluster
// the gaps fall far below 1e-6 d while positions are of order L, so an event time computed from
// a difference of positions would carry an absolute round-off of ulp(L) ~ 1e-13 and could come
// out negative or make two rods overlap. A gap carries its own relative precision instead: it is
// stored with the time of its last update and its rate of change (the relative velocity), it is
// set to exactly zero at its own collision and clamped at zero when brought up to date, so no
// overlap and no event in the past can arise. Positions y_i are kept lazily beside the gaps (with
// the time of each rod's last event) only for the observables, where round-off is harmless.
//
// Time is kept relative to an epoch that is moved forward every epoch_length() (all stored
// times are brought up to date and shifted), so that differences of nearby event times keep full
// precision even after 10^10 time units of simulation. The epoch is a fixed fraction of t0, so
// that one dimensionless system follows the same trajectory in any unit system: scaling t0 by a
// power of two scales every stored time, and so every rounding, exactly.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "common/state_io.h"
#include "engine/collapse_watch.h"
#include "engine/collision_rule.h"
#include "engine/contact_time.h"
#include "engine/deferred_sum.h"
#include "engine/event_tree.h"
#include "engine/hot_wall.h"
#include "engine/system.h"

namespace knudsen::engine {

// The observer interface the engine calls (all inline, so an unused hook costs nothing).
struct NullObserver {
  // The total time of the next stop; it may change only in stop().
  double next_stop() const { return std::numeric_limits<double>::infinity(); }
  template <class C>
  void stop(const C&) {}
  // Rod i flew freely from centre x_from to x_to in time dt with velocity v.
  void segment(int, double, double, double, double) {}
  // A collision at contact point x gave the right rod the kinetic energy dE (signed).
  void exchange(double, double) {}
  // Optional, the inline path: whether rod i's flight that ends at centre x can go to
  // inline_segment(i, dt, v) instead of segment(), and exchange() too, without any call (see
  // Chain::run_inline). An observer without them has every event run by the full loop.
  bool inline_flight(int, double) const { return true; }
  void inline_segment(int, double, double) {}
};

struct Counters {
  std::uint64_t collisions = 0;
  std::uint64_t hot_wall_hits = 0;
  std::uint64_t right_wall_hits = 0;
  long double energy_injected = 0;    // by the hot wall: sum of (new - old) kinetic energy
  long double energy_dissipated = 0;  // in collisions
  std::uint64_t elastic_by_tc = 0;    // collisions the TC model made elastic
};

// Counters in checkpoints.
void save(StateWriter& out, const Counters& c);
Counters load_counters(StateReader& in);

class Chain {
 public:
  // 2.048 t0: 2048 time units in the paper's units (L = 1000, T0 = 1, t0 = 1000).
  static double epoch_length(const System& sys) { return 2048 * (sys.t0() / 1000); }

  Chain(const System& sys, std::uint64_t seed);

  // Initial conditions. homogeneous: positions uniform among non-overlapping configurations,
  // velocities from the hot-wall distribution with random signs (the paper's). cluster: rod 0 at
  // the hot wall leaving with a hot-wall speed, rods 1..N-1 close-packed against the right wall
  // at rest (zero momentum, so the cluster cannot drift as a rigid body).
  void init_homogeneous();
  void init_cluster();
  // Explicit state (reduced positions y_i and velocities), for tests.
  void init_state(const std::vector<double>& centres, const std::vector<double>& velocities);

  // Runs until the total simulated time reaches t_end, calling the observer's hooks; at each of
  // the observer's scheduled stops all rods are flushed into it first, unless it has a
  // flush_at_stop() that says this stop reads nothing a flush would bring up to date.
  template <class Observer>
  void run_until(double t_end, Observer& obs);
  // Runs at most `events` further events (or until t_end); returns the number run. Throws
  // InelasticCollapse (engine/collapse_watch.h) when the simulated time stalls.
  template <class Observer>
  std::uint64_t run_events(std::uint64_t events, double t_end, Observer& obs) {
    return tc_ > 0 ? advance<true>(events, t_end, obs) : advance<false>(events, t_end, obs);
  }

  // The TC model of Luding & McNamara, Granular Matter 1, 113 (1998): a collision within time
  // tc (time units) of either partner's previous collision with a rod is elastic, which removes
  // inelastic collapse. 0 switches it off. The run without it has its own instantiation of the
  // event loop, so the model costs nothing when off.
  void set_tc(double tc);
  double tc() const { return tc_; }

  const System& system() const { return sys_; }
  int size() const { return sys_.N; }
  double time() const { return base_ + now_; }
  const Counters& counters() const { return counters_; }
  Rng& rng() { return rng_; }
  const Rng& rng() const { return rng_; }

  // The state at the current time.
  double centre(int i) const;
  double velocity(int i) const { return rod(i).v; }
  // Gap k (0..N, in the reduced point-gas frame) brought up to now with its rate, clamped at 0.
  double gap(int k) const {
    const Gap& a = gap_at(k);
    const double g = a.g + a.rate * (now_ - a.t);
    return g > 0 ? g : 0.0;
  }
  double kinetic_energy() const;
  double sum_centres(int first) const;  // sum of x_i over i >= first

  // The whole dynamical state (rods, gaps, clock, event times, random-number state, counters, TC
  // times, watchdog), for checkpoints: a chain built with the same System and loaded continues
  // bit-identically. The event tree is rebuilt from its leaf times, which gives the same root
  // because ties go to the lowest slot whatever the order of updates.
  void save(StateWriter& out) const;
  void load(StateReader& in);
  // The FNV-1a hash of save()'s bytes: two runs that agree on it are in the same state to the
  // last bit (a published run's fingerprint lets a later binary show that it still makes it).
  std::uint64_t fingerprint() const;

  // Flushes every rod's free flight up to now into the observer, without changing the dynamics.
  template <class Observer>
  void flush(Observer& obs);

 private:
  // A gap: its value at time t and its rate of change, together because they are used together.
  struct Gap {
    double g, t, rate;
  };
  // A rod: its reduced position at time t, its velocity, and x - y for its centre x.
  struct Rod {
    double y, t, v, offset;
  };
  // Gap k and rod k (on the gap's right) in one record of one cache line, cell_[k + 1]: an
  // event's gaps and rods then lie at fixed offsets from one address. Rods -1 and N are
  // sentinels at rest beyond the walls, with velocities +0 and -0, so that a collision next to a
  // wall makes the rates of its outer gaps with the same operations as any other, to the bit:
  // x - (+0) = x and (-0) - x = -x, signed zeros included. Gap -1 is not used.
  struct alignas(64) Cell {
    Gap gap;
    Rod rod;
  };
  Gap& gap_at(int k) { return cell_[k + 1].gap; }
  const Gap& gap_at(int k) const { return cell_[k + 1].gap; }
  Rod& rod(int i) { return cell_[i + 1].rod; }
  const Rod& rod(int i) const { return cell_[i + 1].rod; }
  // One part of the first n rods or gaps, as a column (checkpoints).
  template <class Part>
  std::vector<double> column(int n, Part part) const {
    std::vector<double> c;
    for (int k = 0; k < n; ++k) c.push_back(part(cell_[k + 1]));
    return c;
  }
  double collision_time(int k) const {
    const Gap& a = gap_at(k);
    return contact_time(a.g, a.t, a.rate);
  }
  // Brings gap k up to now with its old rate, then gives it the new rate and reschedules it.
  [[gnu::always_inline]] void refresh_gap(int k, double new_rate) {
    gap_at(k) = Gap{gap(k), now_, new_rate};
    tree_.set(k, collision_time(k));
  }
  // Gap k has just closed (its event): it opens at `rate`, so it has no event.
  [[gnu::always_inline]] void reset_gap(int k, double rate) {
    gap_at(k) = Gap{0.0, now_, rate};
    tree_.set(k, EventTree::kNever);
  }
  double rate(int k) const;  // from the velocities of the rods on both sides
  double x_of(int i, double y) const { return y + rod(i).offset; }
  template <class Observer>
  void fly(int i, double y_end, Observer& obs) {
    Rod& r = rod(i);
    obs.segment(i, r.y + r.offset, y_end + r.offset, now_ - r.t, r.v);
    arrive(r, y_end);
  }
  // A rod's flight ends at y_end now.
  void arrive(Rod& r, double y_end) {
    r.y = y_end;
    r.t = now_;
  }
  double y_now(int i) const {
    const Rod& r = rod(i);
    return r.y + r.v * (now_ - r.t);
  }
  void reschedule_all();
  void validate_loaded() const;  // throws CorruptState
  void new_epoch();
  template <bool kTc, class Observer>
  std::uint64_t advance(std::uint64_t events, double t_end, Observer& obs);
  template <bool kTc, class Observer>
  std::uint64_t run_inline(std::uint64_t events, double horizon, Restitution inelastic,
                           DeferredSum& dissipated, Observer& obs);
  // The collision of rods k - 1 and k at now_, where the left one is at y: `fly` takes both rods'
  // flights there. kWatch: the collapse watch checks at every kEvery-th collision (run_inline
  // leaves those to the full loop and compiles it out).
  template <bool kTc, bool kWatch, class Observer, class Fly>
  [[gnu::always_inline]] inline void collide(int k, double y, const Restitution& inelastic,
                                             DeferredSum& dissipated, Observer& obs, Fly fly);

  System sys_;
  Rng rng_;
  double lf_;               // free length L - N d
  double epoch_;            // epoch_length()
  double half_d_;           // d / 2
  double base_ = 0;         // total time of the current epoch's origin
  double now_ = 0;          // time since the epoch's origin
  std::vector<Cell> cell_;  // N + 2
  EventTree tree_;
  Counters counters_;
  double tc_ = 0;
  std::vector<double> last_;  // per rod: time of its last collision with a rod (TC model only)
  CollapseWatch watch_;
};

template <class Observer>
void Chain::flush(Observer& obs) {
  for (int i = 0; i < sys_.N; ++i) fly(i, y_now(i), obs);
}

template <class Observer>
void Chain::run_until(double t_end, Observer& obs) {
  run_events(std::numeric_limits<std::uint64_t>::max(), t_end, obs);
}

template <bool kTc, class Observer>
std::uint64_t Chain::advance(std::uint64_t events, double t_end, Observer& obs) {
  const int N = sys_.N;
  const Restitution inelastic(sys_.e);
  std::uint64_t done = 0;
  DeferredSum dissipated(counters_.energy_dissipated);  // flushed before the observer's stops
  // An event before the horizon (the observer's next stop, t_end and the next epoch, in the
  // epoch's time) needs no other test; the horizon moves only at a stop or a new epoch.
  const auto horizon_now = [&] {
    return std::min(std::min(obs.next_stop() - base_, t_end - base_), epoch_);
  };
  double horizon = horizon_now();
  int skip_inline = 0, backoff = 0;  // see below
  while (done < events) {
    if constexpr (requires { obs.inline_flight(0, 0.0); }) {
      // The call costs more than its tests when it runs nothing, as it mostly does in a dilute
      // gas, where most flights cross bins: after each run of none it is skipped for twice as
      // many events as the last time (up to 15), and after a run of some, not at all.
      if (skip_inline == 0) {
        const std::uint64_t run =
            run_inline<kTc>(events - done, horizon, inelastic, dissipated, obs);
        done += run;
        backoff = run > 0 ? 0 : std::min(2 * backoff + 1, 15);
        skip_inline = backoff;
        if (done == events) break;
      } else {
        --skip_inline;
      }
    }
    const double next = tree_.min_time();
    if (!(next < horizon)) {
      const double stop = obs.next_stop() - base_;
      const double end = t_end - base_;
      const double first = std::min(next, std::min(stop, end));
      if (first >= epoch_) {  // nothing happens before the next epoch: move the clock's origin
        now_ = std::max(now_, epoch_ * std::floor(first / epoch_));
        new_epoch();
        horizon = horizon_now();
        continue;
      }
      if (stop <= next && stop <= end) {  // an observer's scheduled stop comes first
        now_ = stop > now_ ? stop : now_;
        dissipated.flush();
        if constexpr (requires { obs.flush_at_stop(); }) {
          if (obs.flush_at_stop()) flush(obs);
        } else {
          flush(obs);
        }
        obs.stop(*this);
        horizon = horizon_now();
        continue;
      }
      if (end <= next) {
        now_ = end > now_ ? end : now_;
        break;
      }
    }
    now_ = next > now_ ? next : now_;
    const int k = tree_.min_slot();
    ++done;
    if (k == 0) {  // rod 0 at the hot wall: it leaves with a fresh speed
      fly(0, 0.0, obs);
      const double v_old = rod(0).v;
      const double v_new = sample_hot_wall_speed(rng_, sys_.T0);
      rod(0).v = v_new;
      counters_.energy_injected += 0.5 * (v_new * v_new - v_old * v_old);
      ++counters_.hot_wall_hits;
      reset_gap(0, v_new);
      if (N > 1) {
        refresh_gap(1, rod(1).v - v_new);
      } else {
        refresh_gap(1, -v_new);
      }
      tree_.settle(0, 1);
    } else if (k == N) {  // rod N-1 at the elastic right wall
      fly(N - 1, lf_, obs);
      rod(N - 1).v = -rod(N - 1).v;
      ++counters_.right_wall_hits;
      reset_gap(N, -rod(N - 1).v);
      refresh_gap(N - 1, N > 1 ? rod(N - 1).v - rod(N - 2).v : rod(0).v);
      tree_.settle(N - 1, N);
    } else {  // rods k-1 and k touch
      collide<kTc, true>(k, y_now(k - 1), inelastic, dissipated, obs,
                         [&](int i, double y) { fly(i, y, obs); });
    }
  }
  return done;
}

template <bool kTc, bool kWatch, class Observer, class Fly>
void Chain::collide(int k, double y, const Restitution& inelastic, DeferredSum& dissipated,
                    Observer& obs, Fly fly) {
  const int i = k - 1, j = k;
  fly(i, y);
  fly(j, y);
  const double vi = rod(i).v, vj = rod(j).v;
  static constexpr Restitution elastic(1.0);  // the TC model's rule, the same for every run
  const Restitution* rule = &inelastic;
  if constexpr (kTc) {
    if (now_ - last_[i] < tc_ || now_ - last_[j] < tc_) {
      rule = &elastic;
      ++counters_.elastic_by_tc;
    }
    last_[i] = now_;
    last_[j] = now_;
  }
  const PairVelocities out = rule->collide(vi, vj);
  rod(i).v = out.left;
  rod(j).v = out.right;
  const double gain = 0.5 * (out.right * out.right - vj * vj);
  dissipated.add(rule->energy_loss(vi, vj));
  ++counters_.collisions;
  if constexpr (kWatch) {
    if ((counters_.collisions & (CollapseWatch::kEvery - 1)) == 0)
      watch_.check(time(), counters_.collisions);
  }
  obs.exchange(x_of(i, y) + half_d_, gain);
  reset_gap(k, out.right - out.left);
  refresh_gap(k - 1, out.left - rod(k - 2).v);  // (the sentinels at the walls, see Cell)
  refresh_gap(k + 1, rod(k + 1).v - out.right);
  tree_.settle(k - 1, k + 1);
}

// Why a second loop: x86-64 has no callee-saved floating-point registers, so every double that
// is live across a call is kept on the stack, and the full loop calls the observer's slow paths
// (a rod changing bin, the expansions), the hot wall's random numbers and the collapse watch,
// rarely but from inside the event. This loop runs the collisions that need none of them, the
// observer's inline path only, and calls nothing: the event's values and the loop's constants
// stay in registers. It returns, with the event not begun, at the first event that needs the
// full loop, which makes the same operations in the same order, so the bits are the same.
template <bool kTc, class Observer>
[[gnu::noinline]] std::uint64_t Chain::run_inline(std::uint64_t events, double horizon,
                                                  const Restitution inelastic,
                                                  DeferredSum& dissipated, Observer& obs) {
  // Every event here is a collision, so the collapse watch's next check comes after this many.
  const std::uint64_t before_check =
      (CollapseWatch::kEvery - 1) - (counters_.collisions & (CollapseWatch::kEvery - 1));
  events = std::min(events, before_check);
  const unsigned rod_pairs = static_cast<unsigned>(sys_.N - 1);  // slots 1..N-1
  std::uint64_t done = 0;
  while (done < events) {
    const double next = tree_.min_time();
    const int k = tree_.min_slot();
    if (!(next < horizon) || static_cast<unsigned>(k - 1) >= rod_pairs) break;  // a wall
    now_ = next > now_ ? next : now_;  // (the full loop sets it again, to the same value)
    const double y = y_now(k - 1);
    if (!obs.inline_flight(k - 1, x_of(k - 1, y)) || !obs.inline_flight(k, x_of(k, y))) break;
    ++done;
    collide<kTc, false>(k, y, inelastic, dissipated, obs, [&](int i, double y_end) {
      Rod& r = rod(i);
      obs.inline_segment(i, now_ - r.t, r.v);
      arrive(r, y_end);
    });
  }
  return done;
}

}  // namespace knudsen::engine
