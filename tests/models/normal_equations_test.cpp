#include "models/normal_equations.h"

#include "approx.h"

using knudsen::models::solve_normal_equations;
using knudsen::test::approx;

TEST_CASE("The normal equations of a weighted straight line give its closed-form fit", "[fit]") {
  // y = a + b x with errors σ_i: the closed form has Δ = S Sxx - Sx², var a = Sxx/Δ,
  // var b = S/Δ, cov = -Sx/Δ, and the estimates from the weighted sums.
  const double x[] = {0.0, 1.0, 2.5, 4.0, 7.0}, y[] = {1.1, 2.9, 6.2, 8.8, 15.3},
               s[] = {0.1, 0.2, 0.15, 0.3, 0.25};
  double S = 0, Sx = 0, Sxx = 0, Sy = 0, Sxy = 0;
  Eigen::MatrixXd J(5, 2);
  Eigen::VectorXd r(5);
  for (int i = 0; i < 5; ++i) {
    const double w = 1 / (s[i] * s[i]);
    S += w, Sx += w * x[i], Sxx += w * x[i] * x[i], Sy += w * y[i], Sxy += w * x[i] * y[i];
    J(i, 0) = 1 / s[i];
    J(i, 1) = x[i] / s[i];
    r(i) = y[i] / s[i];  // the residuals at a = b = 0
  }
  const double D = S * Sxx - Sx * Sx;
  const auto ne = solve_normal_equations(J, r);
  REQUIRE(ne.regular);
  SECTION("one Gauss-Newton step from zero lands on the least-squares line") {
    CHECK(ne.step(0) == approx((Sxx * Sy - Sx * Sxy) / D, 1e-12));
    CHECK(ne.step(1) == approx((S * Sxy - Sx * Sy) / D, 1e-12));
  }
  SECTION("the inverse normal matrix is the parameters' covariance") {
    CHECK(ne.covariance(0, 0) == approx(Sxx / D, 1e-12));
    CHECK(ne.covariance(1, 1) == approx(S / D, 1e-12));
    CHECK(ne.covariance(0, 1) == approx(-Sx / D, 1e-12));
    CHECK(ne.covariance(1, 0) == approx(ne.covariance(0, 1), 1e-12));
  }
}

TEST_CASE("A parameter the data do not fix makes the normal equations singular", "[fit]") {
  SECTION("two parameters that enter only as their sum are flagged, with no finite variance") {
    Eigen::MatrixXd J(4, 2);
    J << 1, 1, 2, 2, 3, 3, 4, 4;
    const auto ne = solve_normal_equations(J, Eigen::VectorXd::Ones(4));
    CHECK_FALSE(ne.regular);
    CHECK(std::isinf(ne.covariance(0, 0)));
  }
  SECTION("a Jacobian of the wrong shape is refused") {
    CHECK_THROWS_AS(solve_normal_equations(Eigen::MatrixXd::Ones(3, 2), Eigen::VectorXd::Ones(4)),
                    std::invalid_argument);
  }
}
