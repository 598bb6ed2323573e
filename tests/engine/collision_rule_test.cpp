#include "engine/collision_rule.h"

#include "approx.h"

using knudsen::engine::collide;
using knudsen::engine::collision_energy_loss;
using knudsen::test::approx;

TEST_CASE("The two-body rule conserves momentum and scales the relative velocity by -e",
          "[engine]") {
  for (double e : {0.1, 0.5, 0.9, 0.9999, 1.0}) {
    for (auto [v1, v2] : {std::pair{1.0, -0.5}, std::pair{2.5, 0.25}, std::pair{-0.1, -3.0}}) {
      CAPTURE(e, v1, v2);
      const auto out = collide(v1, v2, e);
      CHECK(out.left + out.right == approx(v1 + v2, 1e-15, 1e-15));
      CHECK(out.left - out.right == approx(-e * (v1 - v2), 1e-14, 1e-15));
    }
  }
}

TEST_CASE("The energy lost in a collision is (1 - e^2) (v1 - v2)^2 / 4", "[engine]") {
  // With total momentum P = v1 + v2 and relative velocity u = v1 - v2, the kinetic energy is
  // P^2/4 + u^2/4; P is kept and u becomes -e u, so the loss is (1 - e^2) u^2 / 4.
  for (double e : {0.3, 0.9, 0.99}) {
    const double v1 = 1.3, v2 = -0.7;
    const auto out = collide(v1, v2, e);
    const double before = 0.5 * (v1 * v1 + v2 * v2),
                 after = 0.5 * (out.left * out.left + out.right * out.right);
    CAPTURE(e, before, after);
    CHECK(before - after == approx(collision_energy_loss(v1, v2, e), 1e-13));
  }
}

TEST_CASE("An elastic collision exchanges the velocities", "[engine]") {
  const auto out = collide(0.75, -1.25, 1.0);
  CHECK(out.left == -1.25);
  CHECK(out.right == 0.75);
}
