#include "engine/hot_wall.h"

#include <cmath>

#include "approx.h"

using namespace knudsen::engine;

TEST_CASE("Hot-wall speeds have the moments of p(v) = (v/T0) exp(-v^2/2T0)", "[engine]") {
  // <v> = sqrt(pi T0 / 2), <v^2> = 2 T0, <v^4> = 8 T0^2, so var(v) = (2 - pi/2) T0 and
  // var(v^2) = 4 T0^2. The tolerance is five standard errors of the sample means.
  const double T0 = 2.5;
  const int n = 2000000;
  Rng rng(42);
  double s1 = 0, s2 = 0, vmin = 1e300;
  for (int i = 0; i < n; ++i) {
    const double v = sample_hot_wall_speed(rng, T0);
    s1 += v;
    s2 += v * v;
    vmin = std::min(vmin, v);
  }
  const double m1 = s1 / n, m2 = s2 / n;
  const double e1 = std::sqrt((2 - M_PI / 2) * T0 / n), e2 = std::sqrt(4 * T0 * T0 / n);
  CAPTURE(m1, m2, e1, e2);
  CHECK(std::fabs(m1 - std::sqrt(M_PI * T0 / 2)) < 5 * e1);
  CHECK(std::fabs(m2 - 2 * T0) < 5 * e2);
  CHECK(vmin > 0);
}

TEST_CASE("The uniform generator never returns 0 where a logarithm follows", "[engine]") {
  Rng rng(7);
  for (int i = 0; i < 1000000; ++i) REQUIRE(rng.uniform_open0() > 0);
}
