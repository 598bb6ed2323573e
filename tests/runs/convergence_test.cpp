// The summaries of nested prefixes: the longest is the whole run's, and an AR(1) series' errors
// fall as 1/sqrt(t).
#include "runs/convergence.h"

#include <cmath>
#include <random>

#include "approx.h"
#include "runs/ensemble.h"
#include "runs/synthetic_records.h"

using namespace knudsen;
using knudsen::test::approx;

TEST_CASE("The prefix of every batch gives the whole run's summaries", "[runs]") {
  runs::EnsembleConfig e;
  e.md.system = {20, 1000.0, 1.0, 0.99, 1.0};
  e.md.duration = 50 * e.md.system.t0();
  e.md.transient = 10 * e.md.system.t0();
  e.md.seed = 7;
  e.md.bin = 1.0;
  e.replicas = 2;
  const auto res = runs::run_ensemble(e);
  const int B = static_cast<int>(res.records.front().series.window_time.size());
  REQUIRE(B > 16);
  for (const auto& name : runs::convergence_names()) {
    // The whole run's value comes from the profile's bin sums, the prefix's from the batch
    // series: they are the same integrals summed in another order.
    const auto whole = runs::observable_summary(res.records, e.md.system, e.md.bin, name);
    const auto prefix = runs::observable_summary(res.records, e.md.system, e.md.bin, name, B);
    CAPTURE(name, whole.value, prefix.value);
    CHECK(prefix.value == approx(whole.value, 1e-9));
    CHECK(prefix.error_blocking == approx(whole.error_blocking, 1e-9));
    CHECK(prefix.error_replicas == approx(whole.error_replicas, 1e-6));
    CHECK(prefix.converged == whole.converged);
  }
  const auto rows = runs::prefix_summaries(res.records, e.md.system, e.md.bin);
  CHECK(rows.back().batches == B);
  CHECK(rows.back().averaged_time == approx(2 * res.records.front().averaged_time));
}

TEST_CASE("The errors of an AR(1) series' prefixes fall as one over the root of the time",
          "[runs]") {
  // 32 replicas of 1024 batches of x_b = 1 + 0.3 (x_{b-1} - 1) + 0.01 g: the window's density
  // and S both follow it. Its correlation time, (1 + 0.3) / (1 - 0.3) = 1.9 batches, is far below
  // the prefixes the slope is fitted on, so blocking and replica errors both go as 1/sqrt(b).
  const engine::System sys{10, 1000.0, 1.0, 0.9, 1.0};
  const double bin = 1.0;
  std::mt19937_64 rng(11);
  std::normal_distribution<double> g(0.0, 0.01);
  double x = 1;
  const auto records = test::synthetic_records(32, 1024, [&](int b) {
    if (b == 0) x = 1;
    x = 1 + 0.3 * (x - 1) + g(rng);
    return x;
  });
  const auto rows = runs::prefix_summaries(records, sys, bin);
  // Tolerances: the blocking error of 32 replicas is known to a few per cent at each prefix;
  // the replica error (31 degrees of freedom) to 13%, about 0.1 in a slope over a factor 16.
  const double nb = runs::error_slope(rows, 0, false), nr = runs::error_slope(rows, 0, true);
  const double sb = runs::error_slope(rows, 2, false), sr = runs::error_slope(rows, 2, true);
  CAPTURE(nb, nr, sb, sr);
  CHECK(nb == approx(-0.5, 0, 0.08));
  CHECK(nr == approx(-0.5, 0, 0.15));
  // S is the mean of the same series here: the same errors.
  CHECK(sb == approx(nb));
  CHECK(sr == approx(nr));
  CHECK(rows.back().observables[0].converged);
}

TEST_CASE("The log-log slope of a power law is its exponent, whatever the units", "[runs]") {
  std::vector<double> x, y, x2, y2;
  for (double v : {1.0, 3.0, 10.0, 30.0, 100.0}) {
    x.push_back(v);
    y.push_back(2 / std::sqrt(v));
    x2.push_back(1e3 * v);          // another time unit
    y2.push_back(1e-5 * y.back());  // and another unit of the error
  }
  CHECK(runs::log_slope(x, y) == approx(-0.5, 1e-12));
  CHECK(runs::log_slope(x2, y2) == approx(-0.5, 1e-12));
  CHECK(std::isnan(runs::log_slope({1.0}, {1.0})));
}

TEST_CASE("Prefix lengths are distinct, ascending and end at every batch", "[runs]") {
  const auto p = runs::prefix_lengths(1024);
  REQUIRE(!p.empty());
  CHECK(p.back() == 1024);
  CHECK(p.front() == 2);
  for (std::size_t i = 1; i < p.size(); ++i) CHECK(p[i] > p[i - 1]);
}

TEST_CASE("A run whose replicas all drift alike is not converged, however well they agree",
          "[runs]") {
  // 8 replicas of 256 batches rising from 1 to 1.01 under noise of 0.01 a batch: too slow a
  // trend for blocking to see a correlation (lag one: about 0.08), and every replica drifts the
  // same way, so the two errors agree; but the means of the first tenth and of the second half
  // differ by 0.007, about 9 of their errors.
  const engine::System sys{10, 1000.0, 1.0, 0.9, 1.0};
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g(0.0, 0.01);
  const auto records =
      test::synthetic_records(8, 256, [&](int b) { return 1 + 0.01 * b / 256 + g(rng); });
  const auto s = runs::observable_summary(records, sys, 1.0, "spread_S", 256);
  CAPTURE(s.drift, s.reason(), s.F, s.F_hi);
  CHECK_FALSE(s.converged);
  CHECK(s.drift == approx(9, 0.5));
  CHECK(s.reason().find("drifts") != std::string::npos);
}
