// The relaxation estimator on series of known relaxation: an exponential approach, a stationary
// series and one too slow for the run.
#include "runs/relaxation.h"

#include <cmath>
#include <random>

#include "approx.h"
#include "runs/synthetic_records.h"

using namespace knudsen;
using knudsen::test::approx;

namespace {
const engine::System kSystem{10, 1000.0, 1.0, 0.9, 1.0};

// 32 replicas of 1024 batches of length 1: y_inf + A times the batch's mean of exp(-t / tau),
// plus independent noise of `noise` a batch.
std::vector<runs::ReplicaRecord> relaxing(double y_inf, double A, double tau, double noise,
                                          unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, noise);
  return test::synthetic_records(32, 1024, [&](int b) {
    return y_inf + A * tau * (std::exp(-b / tau) - std::exp(-(b + 1) / tau)) + g(rng);
  });
}
}  // namespace

TEST_CASE("An exponential approach gives its tau, beta = 1, its limit and five tau of transient",
          "[runs]") {
  const double tau = GENERATE(3.0, 40.0, 150.0);
  const auto r = runs::relaxation(relaxing(5.0, -4.0, tau, 0.2, 7), kSystem, 1.0, "spread_S");
  const auto& f = r.fit;
  CAPTURE(tau, f.tau, f.tau_lo, f.tau_hi, f.beta, f.relax_lo, f.relax_hi, f.y_inf, f.amplitude,
          f.amplitude_err, f.chi2, f.dof);
  REQUIRE(r.windows.size() == 11);  // [0,1), [1,2), [2,4), ..., [512,1024)
  CHECK(r.windows.back().t_hi == 1024);
  CHECK(f.resolved);
  CHECK(f.tau_lo <= tau);
  CHECK(f.tau_hi >= tau);
  CHECK(f.tau == approx(tau, 0.05));
  CHECK(f.tau_hi < 1.5 * tau);
  CHECK(f.beta == approx(1.0, 0.15));
  CHECK(f.y_inf == approx(5.0, 0.01));
  CHECK(f.relax_lo <= runs::kTransientTaus * tau);
  CHECK(f.relax_hi >= runs::kTransientTaus * tau);
  CHECK(f.transient_needed == f.relax_hi);
  // chi^2 of an exact model is of the order of its degrees of freedom.
  CHECK(f.chi2 < f.dof + 5 * std::sqrt(2.0 * f.dof));
}

TEST_CASE("A delayed, compressed relaxation is followed with beta > 1", "[runs]") {
  // exp(-(t/200)^2): nothing for the first tens of batches, then a fast fall; the transient is
  // the time to exp(-5), 200 sqrt(5).
  std::mt19937_64 rng(10);
  std::normal_distribution<double> g(0.0, 0.05);
  const auto records = test::synthetic_records(32, 1024, [&](int b) {
    return 3.0 - 3.0 * std::exp(-std::pow((b + 0.5) / 200.0, 2)) + g(rng);
  });
  const auto f = runs::relaxation(records, kSystem, 1.0, "spread_S").fit;
  CAPTURE(f.tau, f.tau_lo, f.tau_hi, f.beta, f.relax_lo, f.relax_hi, f.chi2, f.dof);
  CHECK(f.resolved);
  CHECK(f.beta == approx(2.0, 0.2));
  CHECK(f.relax_lo <= 200 * std::sqrt(5.0));
  CHECK(f.relax_hi >= 200 * std::sqrt(5.0));
}

TEST_CASE("A stationary series has relaxed within its first window", "[runs]") {
  const auto r = runs::relaxation(relaxing(5.0, 0.0, 10.0, 0.2, 8), kSystem, 1.0, "dilute_n");
  CAPTURE(r.fit.amplitude, r.fit.amplitude_err, r.fit.tau);
  CHECK(r.fit.relaxed_at_once);
  CHECK_FALSE(r.fit.resolved);
  CHECK(r.fit.transient_needed == 1.0);
}

TEST_CASE("A relaxation slower than the run is not relaxed and asks for no finite transient",
          "[runs]") {
  const auto r = runs::relaxation(relaxing(5.0, -4.0, 1e6, 0.02, 9), kSystem, 1.0, "x_cm");
  CAPTURE(r.fit.tau, r.fit.tau_lo, r.fit.tau_hi, r.fit.amplitude, r.fit.amplitude_err);
  CHECK(r.fit.not_relaxed);
  CHECK(std::isinf(r.fit.transient_needed));
}

TEST_CASE("An exactly constant series cannot be fitted and asks for no transient", "[runs]") {
  // Every replica the same constant: no window has an error (a packed start's empty window).
  const auto r = runs::relaxation(relaxing(5.0, 0.0, 10.0, 0.0, 10), kSystem, 1.0, "dilute_n");
  CHECK(r.fit.unfittable);
  CHECK_FALSE(r.fit.resolved);
  CHECK(std::isnan(r.fit.transient_needed));
}

TEST_CASE("Relaxation refuses a single replica", "[runs]") {
  const auto one = test::synthetic_records(1, 64, [](int) { return 1.0; });
  CHECK_THROWS_WITH(runs::relaxation(one, kSystem, 1.0, "spread_S"),
                    Catch::Contains("at least 2 independent replicas"));
}
