// The expansion recorder on trajectories whose depths and times are known, in two systems.
#include "observers/expansions.h"

#include <cmath>

#include "approx.h"

using namespace knudsen;
using knudsen::test::approx;
using X = observers::ExpansionRecorder;

namespace {

// Rod 1's left edge at depth D (a fraction of x1 = L - (N - 1) d): its centre.
double edge_centre(double D, double x1, double d) {
  return x1 * (1 - D) + d / 2;
}

}  // namespace

TEST_CASE("An excursion of the cluster's edge is one expansion with its depth and duration",
          "[observers]") {
  // The same dimensionless motion for N = 20 and N = 567, and in another length unit.
  for (const auto& system :
       {std::tuple{20, 1000.0, 1.0}, std::tuple{567, 1000.0, 1.0}, std::tuple{567, 250.0, 0.25}}) {
    // Plain variables, not a structured binding: clang 14 cannot capture one in a lambda.
    const int N = std::get<0>(system);
    const double L = std::get<1>(system), d = std::get<2>(system);
    CAPTURE(N, L, d);
    const double x1 = L - (N - 1) * d;
    X rec(N, L, d, 1.0, 1e3, 1.0);
    auto edge = [&](double Da, double Db, double dt) {
      rec.segment(1, edge_centre(Da, x1, d), edge_centre(Db, x1, d), dt, 0.0);
    };
    // Out from D = 0 to 0.3 in 30 time units, back to 0 in 60.
    edge(0.0, 0.3, 30.0);
    edge(0.3, 0.0, 60.0);
    const auto g = rec.digest(90.0, 0, 0);
    REQUIRE(g.count == 1);
    CHECK(g.open == 0);
    const auto& x = g.listed.front();
    CHECK(x.start == approx(10.0));             // D passes 0.1 at t = 10
    CHECK(x.duration == approx(30 + 50 - 10));  // and falls below 0.05 at t = 30 + 50
    CHECK(x.depth == approx(0.3));
    // Area of D over [10, 80]: a trapezoid 10..30 (0.1 -> 0.3) and 30..80 (0.3 -> 0.05).
    CHECK(x.area == approx(0.5 * (0.1 + 0.3) * 20 + 0.5 * (0.3 + 0.05) * 50));
    CHECK_FALSE(rec.in_expansion());
    // Time with D in [0.1, 0.3]: 20 out and 40 back; in all, 90.
    double total = 0, deep = 0;
    for (int k = 0; k < X::kDepthBins; ++k) {
      total += rec.depth_time[k];
      if (X::depth_bin_lo(k) >= 0.1 - 1e-12) deep += rec.depth_time[k];
    }
    CHECK(total == approx(90.0));
    CHECK(deep == approx(20.0 + 40.0, 1e-9));
  }
}

TEST_CASE("A launch is counted once, with its speed and where it met the cluster", "[observers]") {
  for (auto [N, L, d, T0] : {std::tuple{20, 1000.0, 1.0, 1.0}, std::tuple{567, 250.0, 0.25, 4.0}}) {
    CAPTURE(N, L, d, T0);
    const double x1 = L - (N - 1) * d;
    X rec(N, L, d, T0, 1e3, 1.0);
    const double u = 0.05 * std::sqrt(T0);  // 0.05 in units of sqrt(T0)
    // The edge goes out to D = 0.4 and waits there while the commuter flies.
    rec.segment(1, edge_centre(0, x1, d), edge_centre(0.4, x1, d), 10.0, 0.0);
    // A launch from the wall (centre d/2), cut in two by an observer's stop, ending on rod 1
    // (its centre d/2 left of rod 1's left side).
    const double meet = edge_centre(0.4, x1, d) - d;
    rec.segment(0, d / 2, d / 2 + 0.5 * (meet - d / 2), 5.0, u);
    rec.segment(0, d / 2 + 0.5 * (meet - d / 2), meet, 5.0, u);
    rec.segment(0, meet, meet - 1, 1.0, -0.3 * u);  // bounced back
    double launches = 0;
    for (double n : rec.launches) launches += n;
    CHECK(launches == 1);
    const int k = X::speed_bin(0.05);
    CHECK(rec.launches[k] == 1);
    CHECK(rec.arrivals[k] == 1);
    CHECK(rec.arrival_sum[k] == approx(0.4, 1e-9));
    // The expansion began (at t = 2.5) during that flight (launched at t = 0): its trigger.
    const auto g = rec.digest(11.0, 0, 0);
    REQUIRE(g.count == 1);
    CHECK(g.open == 1);
    CHECK(g.listed.front().trigger_speed == approx(0.05));
    CHECK(g.listed.front().trigger_time == approx(0.0));
    CHECK(rec.in_expansion());
  }
}

TEST_CASE("The depth and speed bins are decades split in ten", "[observers]") {
  CHECK(X::depth_bin(0) == 0);
  CHECK(X::depth_bin(1e-6) == 0);
  CHECK(X::depth_bin(1.0) == X::kDepthBins - 1);
  for (int k = 1; k < X::kDepthBins; ++k) {
    CHECK(X::depth_bin(X::depth_bin_lo(k) * (1 + 1e-9)) == k);
    if (k + 1 < X::kDepthBins)
      CHECK(X::depth_bin_lo(k + 1) / X::depth_bin_lo(k) == approx(std::pow(10, 0.1), 1e-12));
  }
  CHECK(X::speed_bin(X::speed_bin_lo(11) * 1.0001) == 11);
}

TEST_CASE(
    "A long run's expansions are digested as they come, with their triggers, in bounded memory",
    "[observers]") {
  // 20000 excursions of the edge to D = 0.3, each during a launch of the commuter that is
  // reported only when it ends, after the expansion began: the trigger comes later.
  const int N = 20;
  const double L = 1000, d = 1, x1 = L - (N - 1) * d;
  X rec(N, L, d, 1.0, 50.0, 1.0);
  std::vector<observers::Expansion> all;
  double t = 0;
  for (int i = 0; i < 20000; ++i) {
    const double u = 0.01 * (1 + i % 7);
    rec.segment(1, edge_centre(0, x1, d), edge_centre(0.3, x1, d), 30.0, 0.0);
    rec.segment(1, edge_centre(0.3, x1, d), edge_centre(0, x1, d), 60.0, 0.0);
    rec.segment(0, d / 2, d / 2 + 10, 90.0, u);   // the launch, reported at its end
    rec.segment(0, d / 2 + 10, d / 2, 10.0, -u);  // back to the wall
    rec.segment(1, edge_centre(0, x1, d), edge_centre(0, x1, d), 10.0, 0.0);
    all.push_back({t + 10, 70, 0.3, 0.5 * (0.1 + 0.3) * 20 + 0.5 * (0.3 + 0.05) * 50, u, t});
    t += 100;
  }
  const double batch = 2048;  // as the profile's: at most ExactProfile::kMaxBatches of them
  const int batches = static_cast<int>(t / batch);
  const auto g = rec.digest(t, batch, batches);
  const auto want = observers::digest_expansions(all, 50.0, batch, batches, t);
  CHECK(g.count == 20000);
  CHECK(g.stride == want.stride);
  REQUIRE(g.listed.size() == want.listed.size());
  for (std::size_t i = 0; i < g.listed.size(); ++i) {
    INFO("listed " << i);
    CHECK(g.listed[i].start == approx(want.listed[i].start));
    CHECK(g.listed[i].trigger_speed == approx(want.listed[i].trigger_speed));
    CHECK(g.listed[i].trigger_time == approx(want.listed[i].trigger_time));
  }
  // The depths are the edge's, 0.3 to round-off.
  REQUIRE(g.batch_depth.size() == want.batch_depth.size());
  for (std::size_t b = 0; b < g.batch_depth.size(); ++b) {
    INFO("batch " << b);
    CHECK(g.batch_depth[b] == approx(want.batch_depth[b]));
  }
  REQUIRE(g.record_depth.size() == 1);
  CHECK(g.record_depth[0] == approx(0.3));
  // What a checkpoint holds is the digest and the expansions still waiting for a trigger, not
  // the list: it stays small.
  StateWriter w;
  rec.save(w);
  CHECK(w.bytes().size() < 100000);
  StateReader r(w.bytes());
  X back(N, L, d, 1.0, 50.0, 1.0);
  back.load(r);
  const auto h = back.digest(t, batch, batches);
  CHECK(h.count == g.count);
  CHECK(h.batch_depth == g.batch_depth);
  CHECK(h.listed.size() == g.listed.size());
}
