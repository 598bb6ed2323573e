// The profile's per-rod running sums (a flight that stays in its bin is added to its rod's sums,
// which go into the bin when the rod leaves it or the batch closes) against adding every flight
// into its bin at once, as the profile did before: the same sums re-associated, so every bin of
// every batch agrees to round-off, on runs as the pinned ones (tests/engine/pinned_run_test.cpp).
#include <algorithm>
#include <cmath>

#include "approx.h"
#include "engine/chain.h"
#include "observers/recorder.h"

using namespace knudsen;

namespace {

// The recorder, and beside it a profile that adds each flight at once, closed at the same stops.
struct Both {
  observers::Recorder& rec;
  observers::ExactProfile& at_once;
  double next_stop() const { return rec.next_stop(); }
  bool flush_at_stop() const { return rec.flush_at_stop(); }
  template <class C>
  void stop(const C& chain) {
    const int closed = rec.profile.batch_count();
    rec.stop(chain);
    if (rec.profile.batch_count() > closed) at_once.close_batch();
  }
  void segment(int i, double x_a, double x_b, double dt, double v) {
    rec.segment(i, x_a, x_b, dt, v);
    at_once.add_segment(x_a, x_b, dt, v);
  }
  void exchange(double x, double dE) {
    rec.exchange(x, dE);
    at_once.add_exchange(x, dE);
  }
};

// The largest difference over every bin of every batch, relative to the bin's value; for the
// velocity sums, whose terms cancel, relative to the bin's time times its rms velocity.
double largest_difference(int N, double e, double duration) {
  const engine::System sys{N, 1000.0, 1.0, e, 1.0};
  engine::Chain chain(sys, 7);
  chain.init_cluster();
  engine::NullObserver none;
  const double start = 100 * sys.t0(), end = start + duration * sys.t0();
  chain.run_until(start, none);
  chain.flush(none);
  observers::Recorder rec(sys.L, 1.0, (end - start) / 64, (end - start) / 256, start);
  observers::ExactProfile at_once(sys.L, 1.0, (end - start) / 64);
  Both both{rec, at_once};
  chain.run_until(end, both);
  REQUIRE(rec.profile.batch_count() == 64);
  REQUIRE(at_once.batch_count() == 64);
  double worst = 0;
  const auto rel = [](double a, double b, double scale) {
    return a == b ? 0.0 : std::abs(a - b) / scale;
  };
  for (int b = 0; b < 64; ++b)
    for (int k = 0; k < rec.profile.bins(); ++k) {
      const observers::BinSums &s = rec.profile.batch(b, k), &r = at_once.batch(b, k);
      CHECK((s.time == 0) == (r.time == 0));  // bins no rod visited stay exactly zero
      CHECK(s.exchange == r.exchange);        // the exchange is added as before
      if (r.time == 0) continue;
      const double v_scale = std::sqrt(r.time * r.vel2);
      worst = std::max({worst, rel(s.time, r.time, r.time), rel(s.vel2, r.vel2, r.vel2),
                        rel(s.vel, r.vel, v_scale)});
    }
  return worst;
}

}  // namespace

TEST_CASE("The per-rod running sums give the profile of adding every flight at once",
          "[observers]") {
  struct Run {
    int N;
    double e, duration;
  };
  for (const Run& run : {Run{20, 0.99, 20000}, Run{187, 0.9999, 2000}, Run{567, 0.9999, 100}}) {
    const double worst = largest_difference(run.N, run.e, run.duration);
    INFO("N = " << run.N << ": largest relative difference " << worst);
    CHECK(worst < 1e-12);  // 3e-15 at most when written
  }
}
