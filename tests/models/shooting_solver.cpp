#include "models/shooting_solver.h"

#include <cmath>

#include "approx.h"
#include "hydro_fixtures.h"

using knudsen::test::approx;
using knudsen::test::max_error;
using knudsen::test::problem;
using namespace knudsen::models;

TEST_CASE("Shooting matches the closed form to 1e-8 where the problem is well conditioned",
          "[shooting]") {
  struct Case {
    long long N;
    double e, C;
    Model m;
  };
  for (const Case c :
       {Case{187, 0.9999, 10.0, Model::Vdw}, Case{187, 0.9999, 1.0, Model::Vdw},
        Case{20, 0.9999, 100.0, Model::Vdw}, Case{187, 0.9999, 10.0, Model::Ideal}}) {
    const auto pb = problem(c.N, 1000, c.e, c.C, c.m);
    const ExactSolution exact(pb);
    const ShootingSolution shot(pb, ShootingOptions{1e-12});
    const auto err = max_error(exact, shot);
    INFO("N = " << c.N << ", e = " << c.e << ", C = " << c.C << ", model " << model_name(c.m)
                << ", T_L = " << exact.T_L());
    CHECK(err.T < 1e-8);
    CHECK(err.n < 1e-8);
    CHECK(shot.p() == approx(exact.p(), 1e-9));
    CHECK(shot.Phi0() == approx(exact.Phi0(), 1e-8));
    CHECK(shot.total_mass() == approx(static_cast<double>(c.N), 1e-10));
    // At most a round-off sliver before the wall may be frozen.
    if (shot.x1()) CHECK(*shot.x1() > 1000 - 1e-6);
  }
}

TEST_CASE("The shooting error shrinks with the integrator tolerance", "[shooting]") {
  const auto pb = problem(187, 1000, 0.9999, 10.0);
  const ExactSolution exact(pb);
  double previous = INFINITY;
  for (double rtol : {1e-5, 1e-8, 1e-11}) {
    const auto err = max_error(exact, ShootingSolution(pb, ShootingOptions{rtol}));
    INFO("rtol = " << rtol << ", error in T = " << err.T << ", in n = " << err.n);
    CHECK(err.T < previous);
    CHECK(err.T < 100 * rtol);
    previous = err.T;
  }
}

TEST_CASE("Near the elastic limit e = 1 - 1e-8 shooting still agrees", "[shooting][hard]") {
  const auto pb = problem(187, 1000, 1 - 1e-8, 100.0);
  const auto err = max_error(ExactSolution(pb), ShootingSolution(pb, ShootingOptions{1e-12}));
  INFO("error in T = " << err.T << ", in n = " << err.n);
  CHECK(err.T < 1e-8);
  CHECK(err.n < 1e-8);
}

TEST_CASE("When sN >> 1 shooting freezes a close-packed cluster and stays accurate in max norm",
          "[shooting][hard]") {
  // T̃ near the wall is far below double resolution, so Φ̃(0) cannot be resolved and the
  // trajectory stops at an x̃1 before the wall; beyond it T̃ = 0, ñ = 1, within round-off of exact.
  for (const auto& pb : {problem(900, 1000, 0.99, 1000.0), problem(187, 1000, 0.9999, 100.0)}) {
    const ExactSolution exact(pb);
    const ShootingSolution shot(pb, ShootingOptions{1e-12});
    const auto err = max_error(exact, shot);
    INFO("N = " << pb.N << ", lnT_L = " << exact.lnT_L() << ", error in T = " << err.T
                << ", in n = " << err.n);
    if (exact.x_below_roundoff()) {
      REQUIRE(shot.x1());
      CHECK(std::fabs(*shot.x1() - *exact.x_below_roundoff()) < 5.0);
    }
    CHECK(err.T < 1e-8);
    CHECK(err.n < 1e-8);
    CHECK(shot.total_mass() == approx(static_cast<double>(pb.N), 1e-10));
    const double wall_flux = shot.at_position(1000).Phi;
    CAPTURE(wall_flux, shot.Phi0());
    if (shot.x1()) CHECK(wall_flux == 0.0);
    CHECK(std::fabs(wall_flux) < 1e-6 * shot.Phi0());
  }
}

TEST_CASE("Shooting handles N = L/d - 1, one particle and two particles", "[shooting][hard]") {
  for (const auto& pb : {problem(999, 1000, 0.9999, 100.0), problem(1, 1000, 0.9999, 100.0),
                         problem(2, 1000, 0.9999, 100.0), problem(187, 1000, 0.9999, 1e-3)}) {
    const ExactSolution exact(pb);
    const auto err = max_error(exact, ShootingSolution(pb, ShootingOptions{1e-12}));
    INFO("N = " << pb.N << ", C = " << pb.C << ", error in T = " << err.T << ", in n = " << err.n);
    CHECK(err.T < 1e-8);
    CHECK(err.n < 1e-8);
  }
}
