// Blocking against series whose error of the mean is known.
#include "observers/blocking.h"

#include <cmath>
#include <random>
#include <vector>

#include "approx.h"
#include "runs/summaries.h"

using namespace knudsen;

namespace {

// x_t = phi x_{t-1} + xi_t, xi ~ N(0, 1): the variance of the mean of n values is
// var(x) * 2 tau_int / n with var(x) = 1 / (1 - phi^2) and 2 tau_int = (1 + phi) / (1 - phi).
std::vector<double> ar1(double phi, std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> xi(0.0, 1.0);
  std::vector<double> x(n);
  double v = xi(rng) / std::sqrt(1 - phi * phi);  // start in the stationary state
  for (auto& y : x) y = v = phi * v + xi(rng);
  return x;
}

double ar1_error(double phi, std::size_t n) {
  return std::sqrt((1 + phi) / (1 - phi) / (1 - phi * phi) / n);
}

// The variance of the mean of b consecutive AR(1) values, from gamma(k) = phi^k / (1 - phi^2).
double block_mean_variance(double phi, std::size_t b) {
  double s = 1.0, pk = 1.0;
  for (std::size_t k = 1; k < b; ++k) s += 2.0 * (b - k) / b * (pk *= phi);
  return s / b / (1 - phi * phi);
}

// What blocking's error estimate at `level` converges to: its square is E[s2] / (m - 1) with m
// blocks of 2^level values, E[s2] = var(block mean) - var(mean of all). Blocks still correlated
// at that level make it smaller than the true error.
double expected_blocking_error(double phi, std::size_t n, int level) {
  const std::size_t b = std::size_t{1} << level, m = n / b;
  return std::sqrt((block_mean_variance(phi, b) - block_mean_variance(phi, n)) / (m - 1));
}

}  // namespace

TEST_CASE("Blocking gives the known error of the mean of an AR(1) series", "[observers]") {
  for (double phi : {0.0, 0.5, 0.9, 0.99}) {
    const std::size_t n = std::size_t{1} << 18;
    const auto r = observers::blocking_error(ar1(phi, n, 7));
    const double exact = ar1_error(phi, n), expected = expected_blocking_error(phi, n, r.level);
    // The estimate at level j has about n / 2^j - 1 degrees of freedom: its relative spread is
    // 1 / sqrt(2 (blocks - 1)); allow four of those.
    const double spread = 1 / std::sqrt(2.0 * (r.blocks - 1));
    CAPTURE(phi, exact, expected, r.error, r.level, r.blocks, spread);
    CHECK(r.converged);
    CHECK(std::abs(r.error / expected - 1) <= 4 * spread);
    // The level chosen leaves at most a 20% bias against the true error (n / tau_int >= 2600).
    CHECK(expected / exact >= 0.8);
    // And it is not the naive error of uncorrelated values once the series is correlated.
    if (phi >= 0.9) CHECK(r.level >= 3);
  }
}

TEST_CASE("The blocking errors of many AR(1) series match the scatter of their means",
          "[observers]") {
  const double phi = 0.95;
  const std::size_t n = std::size_t{1} << 14;
  const int R = 200;
  double sum = 0, sum2 = 0, mean_error = 0;
  for (int i = 0; i < R; ++i) {
    const auto r = observers::blocking_error(ar1(phi, n, 1000 + i));
    sum += r.mean;
    sum2 += r.mean * r.mean;
    mean_error += r.error / R;
  }
  const double scatter = std::sqrt((sum2 - sum * sum / R) / (R - 1));
  // The scatter of R Gaussian means has the relative spread 1 / sqrt(2 (R - 1)).
  const double spread = 1 / std::sqrt(2.0 * (R - 1));
  CAPTURE(scatter, mean_error, ar1_error(phi, n), spread);
  CHECK(std::abs(scatter / ar1_error(phi, n) - 1) <= 4 * spread);
  // Blocking is biased low at this length (n / tau_int = 420) by the correlation left between
  // blocks at the plateau level: by less than 20%, never by a factor, and never high.
  CHECK(mean_error / ar1_error(phi, n) >= 0.8);
  CHECK(mean_error / ar1_error(phi, n) <= 1 + 4 * spread);
}

// A replica sees, with probability p, a jump of height H that lasts for its last fraction f:
// the rare slow event of a run. The variance of a replica's mean is the noise's, var/n, plus
// H^2 f^2 p (1 - p), which no single replica that saw no jump can know of.
TEST_CASE("Rare long jumps: blocking alone underestimates, the replica scatter does not",
          "[observers]") {
  const std::size_t n = std::size_t{1} << 12;
  const double H = 1.0, f = 0.25, p = 0.25, noise = 0.1;
  const int R = 200;
  std::mt19937_64 rng(42);
  std::normal_distribution<double> xi(0.0, noise);
  std::bernoulli_distribution jump(p);
  std::vector<runs::ReplicaValue> values;
  double quiet_error = 0;
  int quiet = 0;
  for (int i = 0; i < R; ++i) {
    const bool j = jump(rng);
    std::vector<double> x(n);
    for (std::size_t t = 0; t < n; ++t) x[t] = xi(rng) + (j && t >= (1 - f) * n ? H : 0.0);
    const auto b = observers::blocking_error(x);
    values.push_back({b.mean, b.error, 1.0, b.blocks, b.converged});
    if (!j) quiet_error += b.error, ++quiet;
  }
  quiet_error /= quiet;
  const double exact_one = std::sqrt(noise * noise / n + H * H * f * f * p * (1 - p));
  const auto s = runs::summarise(values);
  // The scatter's relative spread for this two-valued mixture: sqrt((kurtosis - 1) / R) / 2,
  // kurtosis = (1 - 6 p (1 - p)) / (p (1 - p)) + 3; allow four of those.
  const double kurt = (1 - 6 * p * (1 - p)) / (p * (1 - p)) + 3;
  const double spread = std::sqrt((kurt - 1) / R) / 2;
  CAPTURE(exact_one, quiet_error, s.error_replicas * std::sqrt(R), s.error_blocking, spread);
  CHECK(std::abs(s.error_replicas * std::sqrt(R) / exact_one - 1) <= 4 * spread);
  // A replica without a jump reports an error tens of times too small.
  CHECK(quiet_error < 0.1 * exact_one);
  // The combined blocking error misses it too; the two disagree, so the result is flagged.
  CHECK(s.error_blocking < s.error_replicas);
  CHECK(s.error == s.error_replicas);
  CHECK_FALSE(s.converged);
  CHECK(s.F > s.F_hi);
}
