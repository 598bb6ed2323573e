// The verdict rule of the claims table: a verdict by the error when the 3-sigma range of the
// measurement lies wholly inside or wholly outside what the claim allows, else by the sign test
// over the replicas.
#include "pipeline/claims.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

using namespace knudsen::pipeline;

namespace {
Claim claim(double v, double s, double lo, double hi, bool converged = true) {
  Claim c;
  c.value = v;
  c.error = s;
  c.lo = lo;
  c.hi = hi;
  c.converged = converged;
  return c;
}
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

TEST_CASE("A claim is confirmed only when the whole 3-sigma range lies inside its interval",
          "[pipeline][claims]") {
  CHECK(verdict(claim(0.05, 0.001, 0.045, 0.055)) == Verdict::Confirmed);
  CHECK(verdict(claim(0.05, 0.00166, 0.045, 0.055)) == Verdict::Confirmed);   // 3s = 0.00498
  CHECK(verdict(claim(0.05, 0.00168, 0.045, 0.055)) == Verdict::NotSettled);  // 3s = 0.00504
  CHECK(verdict(claim(0.05, 0.002, 0.045, 0.055)) == Verdict::NotSettled);
  // An exact number (s = 0) is decided by the interval alone.
  CHECK(verdict(claim(-0.02, 0.0, -kInf, 0.0)) == Verdict::Confirmed);
  CHECK(verdict(claim(0.02, 0.0, -kInf, 0.0)) == Verdict::Disagrees);
}

TEST_CASE("A claim disagrees only when the whole 3-sigma range lies outside its interval",
          "[pipeline][claims]") {
  CHECK(verdict(claim(1.0, 0.1, -kInf, 0.0)) == Verdict::Disagrees);    // 1 - 0.3 > 0
  CHECK(verdict(claim(0.25, 0.1, -kInf, 0.0)) == Verdict::NotSettled);  // 0.25 - 0.3 < 0
  CHECK(verdict(claim(-1.0, 0.1, 0.0, kInf)) == Verdict::Disagrees);
  CHECK(verdict(claim(-74.9, 0.0, -kInf, -kInf)) == Verdict::Disagrees);  // log 0 claimed
}

TEST_CASE("A measurement whose error is not converged or not finite settles nothing",
          "[pipeline][claims]") {
  CHECK(verdict(claim(0.05, 0.0001, 0.045, 0.055, false)) == Verdict::NotSettled);
  CHECK(verdict(claim(5.0, 0.0001, 0.045, 0.055, false)) == Verdict::NotSettled);
  CHECK(verdict(claim(NAN, 0.0, 0.0, 1.0)) == Verdict::NotSettled);
  CHECK(verdict(claim(0.5, NAN, 0.0, 1.0)) == Verdict::NotSettled);
  CHECK(std::string(verdict_name(Verdict::NotSettled)) == "not settled");
}

TEST_CASE("A run's own summary of an observable sets the claim's error and convergence",
          "[pipeline][claims]") {
  // The summaries md writes: {"value", "error", "converged"}; null where not finite.
  knudsen::runs::MdResult m;
  m.sys = {187, 1000.0, 1.0, 0.9999, 1.0};
  m.meta["observables"]["dilute_n"] = {{"value", 0.00123}, {"error", 1e-8}, {"converged", true}};
  m.meta["observables"]["plateau_T"] = {{"value", 0.98}, {"error", nullptr}, {"converged", true}};
  const Observed n = observed_dilute_n(m), T = observed_plateau_T(m);
  CHECK(n.value == 0.00123);
  CHECK(n.error == 1e-8);
  CHECK(n.converged);
  CHECK(std::isnan(T.error));
  m.meta["observables"]["dilute_n"]["converged"] = false;
  CHECK_FALSE(observed_dilute_n(m).converged);
}

TEST_CASE("A claim that is not settled says how long a run would settle it", "[pipeline][claims]") {
  // 1 +- 0.1 against [0.9, 2]: the lower end 0.1 away, inside the 3-sigma range.
  Claim c = claim(1.0, 0.1, 0.9, 2.0);
  c.averaged_t0 = 1e6;
  c.needed_t0 = 0;
  SECTION("with an error falling as 1/sqrt(t) the range clears the end at 9 times the run") {
    REQUIRE(verdict(c) == Verdict::NotSettled);
    CAPTURE(settling_time(c));
    CHECK(settling_time(c).find("$9\\times10^{6}\\,t_0$") != std::string::npos);
  }
  SECTION("a measured error law sets the exponent") {
    c.beta = 1.0;
    c.beta_measured = true;
    CAPTURE(settling_time(c));
    CHECK(settling_time(c).find("$3\\times10^{6}\\,t_0$") != std::string::npos);
    CHECK(settling_time(c).find("measured") != std::string::npos);
  }
  SECTION("a value at an end of the interval is settled by no run length") {
    c.value = 0.905;
    CHECK(settling_time(c).find("no run length") != std::string::npos);
  }
  SECTION("an error not yet converged needs the summary's own time") {
    c.converged = false;
    c.needed_t0 = 2e7;
    CHECK(settling_time(c).find("$2\\times10^{7}\\,t_0$") != std::string::npos);
  }
  SECTION("a settled claim, or one not from a run, says nothing") {
    CHECK(settling_time(claim(1.0, 0.01, 0.9, 2.0)).empty());
    Claim untimed = claim(1.0, 0.1, 0.9, 2.0);
    CHECK(settling_time(untimed).empty());
  }
}

namespace {
// A claim whose error is not converged, with these replica values.
Claim unconverged(std::vector<double> replicas, double lo, double hi) {
  Claim c = claim(0.0, 1.0, lo, hi, false);
  c.replicas = std::move(replicas);
  return c;
}
}  // namespace

TEST_CASE("A claim whose error is not converged is decided when every replica lies on one side",
          "[pipeline][claims]") {
  const std::vector<double> above = {2.1, 2.5, 3.0, 2.2, 9.0, 2.05, 2.7, 2.3};
  SECTION("all replicas above the interval: disagrees, by the replicas") {
    const Decision d = decide(unconverged(above, 0.0, 2.0));
    CHECK(d.verdict == Verdict::Disagrees);
    CHECK(d.route == Route::Replicas);
  }
  SECTION("all replicas inside: confirmed, one replica far out on the same side included") {
    CHECK(verdict(unconverged(above, 2.0, 10.0)) == Verdict::Confirmed);
  }
  SECTION("one replica on the other side of the end: not settled") {
    auto v = above;
    v[3] = 1.9;
    CHECK(decide(unconverged(v, 0.0, 2.0)).route == Route::None);
  }
  SECTION("fewer than kMinReplicas replicas decide nothing") {
    const std::vector<double> seven(above.begin(), above.begin() + kMinReplicas - 1);
    CHECK(verdict(unconverged(seven, 0.0, 2.0)) == Verdict::NotSettled);
    CHECK(std::pow(2.0, 1 - kMinReplicas) <= kSignLevel);
    CHECK(std::pow(2.0, 2 - kMinReplicas) > kSignLevel);
  }
  SECTION("a replica whose value is not a number decides nothing") {
    auto v = above;
    v[0] = NAN;
    CHECK(verdict(unconverged(v, 0.0, 2.0)) == Verdict::NotSettled);
  }
  SECTION("a model's values at the replicas' C are decided through C") {
    Claim c = unconverged(above, 0.0, 2.0);
    c.through_c = true;
    CHECK(decide(c).route == Route::ThroughC);
  }
  SECTION("a converged error is decided by the error alone, whatever the replicas") {
    Claim c = unconverged(above, 0.0, 2.0);
    c.converged = true;
    c.value = 2.1;
    c.error = 1.0;
    CHECK(decide(c).verdict == Verdict::NotSettled);
  }
}

namespace {
// The fraction of `trials` sets of kMinReplicas replicas, drawn by `draw`, that the rule decides
// against [lo, hi].
template <class Draw>
double decided_fraction(std::mt19937_64& rng, int trials, double lo, double hi, Draw draw) {
  int decided = 0;
  for (int t = 0; t < trials; ++t) {
    std::vector<double> v(kMinReplicas);
    for (auto& x : v) x = draw(rng);
    decided += verdict(unconverged(v, lo, hi)) != Verdict::NotSettled;
  }
  return static_cast<double>(decided) / trials;
}
}  // namespace

TEST_CASE(
    "On heavy-tailed replicas whose median sits at an end the rule decides falsely less "
    "often than its level",
    "[pipeline][claims]") {
  // Any verdict is false here: the truth lies on the end. Three binomial standard errors of
  // slack on the rate.
  const std::uint64_t seed = 20261221;
  const int trials = 40000;
  std::mt19937_64 rng(seed);
  const double slack = 3 * std::sqrt(kSignLevel / trials);
  SECTION("Cauchy replicas (no mean, no variance)") {
    std::cauchy_distribution<double> cauchy(0.0, 1.0);
    const double rate = decided_fraction(rng, trials, 0.0, 1.0, cauchy);
    CAPTURE(seed, trials, kMinReplicas, rate, kSignLevel);
    CHECK(rate <= kSignLevel + slack);
  }
  SECTION("normal replicas, one in eight a thousand times wider (one replica far out)") {
    std::normal_distribution<double> normal(0.0, 1.0);
    std::bernoulli_distribution far(1.0 / kMinReplicas);
    const double rate = decided_fraction(rng, trials, 0.0, 1.0, [&](std::mt19937_64& g) {
      return normal(g) * (far(g) ? 1000.0 : 1.0);
    });
    CAPTURE(seed, trials, kMinReplicas, rate, kSignLevel);
    CHECK(rate <= kSignLevel + slack);
  }
}

TEST_CASE(
    "On replicas made of rare heavy-tailed events whose mean sits at an end the rule's "
    "false-decision rate is what docs/claims.md states",
    "[pipeline][claims]") {
  // Each replica: the mean of its Poisson(events) rare events, each of Pareto(2.5) size (finite
  // variance, infinite skewness), plus a small normal noise; the true mean (the interval's lower
  // end) lies above the median, so "every replica below" comes too often when events are few.
  const std::uint64_t seed = 7;
  const int trials = 40000;
  std::mt19937_64 rng(seed);
  const double alpha = 2.5, mean_event = alpha / (alpha - 1);
  const auto rate_at = [&](double events) {
    std::poisson_distribution<int> count(events);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::normal_distribution<double> noise(0.0, 0.05);
    return decided_fraction(rng, trials, mean_event, mean_event + 10, [&](std::mt19937_64& g) {
      const int k = count(g);
      double sum = 0;
      for (int i = 0; i < k; ++i) sum += std::pow(1 - u(g), -1 / alpha);
      return sum / events + noise(g);
    });
  };
  const double many = rate_at(100), few = rate_at(3);
  CAPTURE(seed, trials, kMinReplicas, many, few, kSignLevel);
  CHECK(many <= kSignLevel + 3 * std::sqrt(kSignLevel / trials));
  CHECK(few > kSignLevel);  // the limitation docs/claims.md states
}

TEST_CASE("The rule decides when the replicas agree on a side", "[pipeline][claims]") {
  const std::uint64_t seed = 11;
  const int trials = 2000;
  std::mt19937_64 rng(seed);
  std::cauchy_distribution<double> far_above(1000.0, 1.0);
  const double rate = decided_fraction(rng, trials, -1.0, 1.0, far_above);
  CAPTURE(seed, trials, rate);
  CHECK(rate > 0.99);
}

TEST_CASE("claims.json and the report's macros give every claim its verdict and route",
          "[pipeline][claims]") {
  Claim by_error = claim(0.05, 0.001, 0.045, 0.055);
  by_error.key = "loss";
  Claim by_replicas = unconverged({3, 4, 5, 6, 7, 8, 9, 10}, -kInf, 2.0);
  by_replicas.key = "onec";
  by_replicas.through_c = true;
  const std::vector<Claim> claims = {by_error, by_replicas};
  const auto j = claims_json(claims, nlohmann::json::object());
  REQUIRE(j.at("claims").size() == 2);
  const auto& a = j.at("claims").at(0);
  const auto& b = j.at("claims").at(1);
  CAPTURE(j.dump(1));
  CHECK(a.at("verdict") == "confirmed");
  CHECK(a.at("route") == "error");
  CHECK(a.at("time_to_settle").is_null());
  CHECK(b.at("verdict") == "disagrees");
  CHECK(b.at("route") == "through C");
  CHECK(b.at("allowed").at(0) == "-inf");
  CHECK(b.at("sign_test_values").size() == 8);
  CHECK(j.at("rule").at("sign_test_level") == kSignLevel);
  LatexNumbers out;
  claims_numbers(out, claims);
  const std::string tex = out.text();
  CAPTURE(tex);
  CHECK(tex.find("kn@claims@loss\\endcsname{confirmed}") != std::string::npos);
  CHECK(tex.find("kn@claims@onecroute\\endcsname{through C}") != std::string::npos);
  CHECK(tex.find("kn@claims@onechi\\endcsname{10.0}") != std::string::npos);
  CHECK(tex.find("(route: through C)") != std::string::npos);  // the list of disagreements
}
