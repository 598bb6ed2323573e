#include "models/exact_solution.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>

#include <cmath>

#include "approx.h"
#include "hydro_fixtures.h"

using knudsen::test::approx;
using knudsen::test::problem;
using namespace knudsen::models;

namespace {

// ∫₀^L̃ ñ dx̃ by adaptive quadrature in x̃, independent of the mass coordinate of the solution.
double quadrature_mass(const ExactSolution& sol) {
  gsl_integration_workspace* w = gsl_integration_workspace_alloc(2000);
  gsl_function F{
      [](double x, void* s) { return static_cast<const ExactSolution*>(s)->at_position(x).n; },
      const_cast<ExactSolution*>(&sol)};
  double result = 0, abserr = 0;
  gsl_error_handler_t* old = gsl_set_error_handler_off();
  gsl_integration_qag(&F, 0, sol.problem().L, 0, 1e-11, 2000, GSL_INTEG_GAUSS61, w, &result,
                      &abserr);
  gsl_set_error_handler(old);
  gsl_integration_workspace_free(w);
  return result;
}

}  // namespace

TEST_CASE("The closed form satisfies the boundary conditions and the conservation of particles",
          "[exact]") {
  for (auto m : {Model::Vdw, Model::Ideal}) {
    // (The ideal gas at C = 100 piles 10^13 particles per d against the wall: no quadrature.)
    for (double C : {1.0, 10.0, m == Model::Vdw ? 100.0 : 3.0}) {
      const auto pb = problem(187, 1000, 0.9999, C, m);
      const ExactSolution sol(pb);
      INFO("model " << model_name(m) << ", C = " << C);
      CHECK(sol.at_position(0).T == approx(1.0, 1e-14));
      CHECK(sol.at_mass(187).x == approx(1000.0, 1e-13));
      CHECK(sol.at_mass(187).Phi == 0.0);
      CHECK(quadrature_mass(sol) == approx(187.0, 1e-9));
      CHECK(sol.T_L() == approx(1 / std::pow(std::cosh(pb.s() * 187 / 2), 2), 1e-12));
    }
  }
}

TEST_CASE("The closed form solves Eqs. (13) and (14) with constant pressure", "[exact]") {
  for (auto m : {Model::Vdw, Model::Ideal}) {
    const auto pb = problem(187, 1000, 0.9999, 10.0, m);
    const ExactSolution sol(pb);
    const double Ceps = pb.C * pb.epsilon;
    for (double x : {1.0, 200.0, 500.0, 800.0, 900.0, 990.0}) {
      INFO("model " << model_name(m) << ", x = " << x);
      // Derivatives by central differences in the mass coordinate: d/dx = ñ d/dm.
      const auto c = sol.at_position(x);
      const double h = 1e-4;
      const auto a = sol.at_mass(c.m - h), b = sol.at_mass(c.m + h);
      const double dTdx = c.n * (b.T - a.T) / (2 * h), dPhidx = c.n * (b.Phi - a.Phi) / (2 * h);
      const double one_minus_n = 1 - pb.excluded() * c.n;
      CHECK(dTdx == approx(-one_minus_n * c.Phi / std::sqrt(c.T), 1e-6));
      CHECK(dPhidx == approx(-Ceps * c.n * c.n * std::pow(c.T, 1.5) / one_minus_n, 1e-6));
      CHECK(pressure(m, c.n, c.T) == approx(sol.p(), 1e-12));
      CHECK(c.Phi * c.Phi ==
            approx(pb.s() * pb.s() * sol.p() * sol.p() * (c.T - sol.T_L()), 1e-10));
      CHECK(c.kappa == approx(conductivity(m, sol.p(), c.T), 1e-12));
    }
  }
}

TEST_CASE("Without dissipation the gas is uniform at the wall temperature", "[exact][limits]") {
  const ExactSolution sol(problem(187, 1000, 1.0, 50.0));
  CHECK(sol.p() == approx(187.0 / (1000 - 187), 1e-14));
  for (double x : {0.0, 400.0, 1000.0}) {
    CAPTURE(x);
    CHECK(sol.at_position(x).T == approx(1.0, 1e-14));
    CHECK(sol.at_position(x).n == approx(0.187, 1e-14));
  }
}

TEST_CASE("For a small C no cluster forms and the first correction is quadratic in sN",
          "[exact][limits]") {
  const auto pb = problem(187, 1000, 0.9999, 1e-3);
  const ExactSolution sol(pb);
  const double u = pb.s() * 187 / 2;
  CHECK(u < 0.1);
  CHECK(sol.T_L() == approx(1 - u * u, 1e-2 * u * u));
  CHECK(sol.at_position(1000).n - sol.at_position(0).n < 0.01 * sol.at_position(0).n);
  CHECK(sol.at_position(1000).n < 0.5);
}

TEST_CASE("When T at the wall underflows a double the solution stays finite and exact",
          "[exact][hard]") {
  // N = 900 in L = 1000 with sN ≈ 5700: T̃_L = sech²(sN/2) ≈ e^{-5676}.
  const auto pb = problem(900, 1000, 0.99, 1000.0);
  const ExactSolution sol(pb);
  const double sN = pb.s() * 900;
  INFO("sN = " << sN);
  CHECK(sol.T_L() == 0.0);
  CHECK(sol.lnT_L() == approx(-sN + 2 * std::log(2.0), 1e-14));
  CHECK(std::isfinite(sol.p()));
  CHECK(sol.p() == approx((1 / pb.s()) / (1000 - 900), 1e-12));  // tanh u = 1, N T̃_L = 0
  CHECK(sol.at_mass(900).x == approx(1000.0, 1e-13));
  CHECK(quadrature_mass(sol) == approx(900.0, 1e-9));
  double last_x = -1, last_T = 2;
  for (int k = 0; k <= 90; ++k) {
    const auto pt = sol.at_mass(10.0 * k);
    CAPTURE(k, pt.x, pt.lnT);
    CHECK(pt.x > last_x);
    CHECK(pt.T <= last_T);
    CHECK(std::isfinite(pt.lnT));
    CHECK(std::isfinite(pt.ln_kappa));
    CHECK(pt.n <= 1.0);
    last_x = pt.x;
    last_T = pt.T;
  }
  REQUIRE(sol.x_below_roundoff());
  CHECK(*sol.x_below_roundoff() < 1000 - 890);
}

TEST_CASE("In the near-elastic limit e = 1 - 1e-8 the solution is a small perturbation",
          "[exact][hard]") {
  const auto pb = problem(187, 1000, 1 - 1e-8, 100.0);
  const ExactSolution sol(pb);
  CHECK(pb.epsilon == approx(2e-8, 1e-7));  // e itself is only a double
  const double u = pb.s() * 187 / 2, s = pb.s();
  CHECK(1 - sol.T_L() == approx(std::pow(std::tanh(u), 2), 1e-10));
  CHECK(sol.p() == approx((std::tanh(u) / s + 187 * sol.T_L() / 2) / 813.0, 1e-13));
  CHECK(sol.p() == approx(187.0 / 813.0, 0.05));
  CHECK(quadrature_mass(sol) == approx(187.0, 1e-10));
}

TEST_CASE("Close to close packing, N = L/d - 1, the density at the hot wall approaches 1",
          "[exact][hard]") {
  const ExactSolution sol(problem(999, 1000, 0.9999, 100.0));
  CHECK(sol.n0() > 0.8);
  CHECK(sol.at_mass(999).x == approx(1000.0, 1e-13));
  CHECK(quadrature_mass(sol) == approx(999.0, 1e-9));
  const ExactSolution hot(problem(999, 1000, 1.0, 0.0));
  CHECK(hot.n0() == approx(0.999, 1e-14));
}

TEST_CASE("One and two particles have the closed form too", "[exact][hard]") {
  for (long long N : {1LL, 2LL}) {
    const auto pb = problem(N, 1000, 0.9999, 100.0);
    const ExactSolution sol(pb);
    CAPTURE(N);
    CHECK(quadrature_mass(sol) == approx(static_cast<double>(N), 1e-10));
    CHECK(sol.T_L() == approx(1 / std::pow(std::cosh(pb.s() * N / 2), 2), 1e-13));
  }
}

TEST_CASE("The exact solution never reaches T = 0 before the wall", "[exact][x1]") {
  // The paper's x̃1, where Φ̃ and T̃ would vanish inside the tube, does not exist: T̃ decreases
  // monotonically to T̃_L = sech²(sN/2) > 0 at the wall and Φ̃ > 0 everywhere before it.
  const ExactSolution sol(problem(187, 1000, 0.9999, 100.0));
  for (double m : {0.0, 100.0, 180.0, 186.0, 186.999}) {
    CAPTURE(m);
    CHECK(sol.at_mass(m).T > 0);
    CHECK(sol.at_mass(m).Phi > 0);
  }
  CHECK(sol.T_L() > 0);
}
