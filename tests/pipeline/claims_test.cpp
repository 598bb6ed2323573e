// The verdict rule of the claims table: a verdict only when the 3-sigma range of the measurement
// lies wholly inside or wholly outside what the claim allows.
#include "pipeline/claims.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <string>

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
