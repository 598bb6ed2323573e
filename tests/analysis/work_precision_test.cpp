// The work-precision measurements on series whose answers are known by construction.
#include "analysis/work_precision.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "approx.h"

using knudsen::test::approx;
namespace pl = knudsen::analysis;

TEST_CASE("An error falling as a power of the CPU time has that power as its log-log slope",
          "[analysis]") {
  const std::vector<double> cpu = {1, 10, 100, 1000};
  std::vector<double> err;
  for (double c : cpu) err.push_back(0.3 * std::pow(c, -0.5));
  CHECK(pl::loglog_slope(cpu, err) == approx(-0.5, 1e-12));
  SECTION("points that are not positive are left out; fewer than two give no slope") {
    CHECK(pl::loglog_slope({0, 1, 10}, {1, 0.3, 0.03}) == approx(-1, 1e-12));
    CHECK(std::isnan(pl::loglog_slope({1}, {1})));
  }
}

TEST_CASE("The CPU time to reach an error interpolates the series in log-log", "[analysis]") {
  pl::WorkPrecisionSeries s;
  s.dur = {1, 2, 3};
  s.cpu = {1, 100, 10000};
  s.err[0] = {1, 0.1, 0.01};
  CHECK(pl::cpu_to_reach(s, 0, 0.1) == approx(100, 1e-12));
  CHECK(pl::cpu_to_reach(s, 0, std::sqrt(0.1)) == approx(10, 1e-12));
  CHECK(pl::cpu_to_reach(s, 0, 2) == 1);
  CHECK(std::isnan(pl::cpu_to_reach(s, 0, 0.001)));
}
