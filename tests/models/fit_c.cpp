#include "models/fit_c.h"

#include <cmath>

#include "approx.h"
#include "common/error.h"
#include "hydro_fixtures.h"
#include "runs/md_result.h"

using knudsen::test::approx;
using knudsen::test::problem;
using namespace knudsen::models;

namespace {
const std::string kSynthetic =
    std::string(KNUDSEN_SOURCE_DIR) + "/tests/models/data/md_synthetic.json";

// The synthetic file's density profile, in the paper's units, and its scene (N = 50, L/d = 200).
DensityProfile synthetic() {
  const auto md = knudsen::runs::read_md_result(kSynthetic);
  return {md.x, md.n, md.n_err};
}
}  // namespace

TEST_CASE("Bin averages of the closed form add up to N", "[fit]") {
  const auto pb = problem(50, 200, 0.999, 20.0);
  std::vector<double> edges;
  for (int i = 0; i <= 40; ++i) edges.push_back(5.0 * i);
  double total = 0;
  for (double n : bin_averaged_density(pb, edges)) total += 5.0 * n;
  CHECK(total == approx(50.0, 1e-12));
}

TEST_CASE("The fit recovers C from a synthetic MD profile made at C = 20", "[fit]") {
  // The file holds the closed-form bin averages at C = 20 displaced by ±σ/2 alternately, so
  // each bin adds 1/4 to χ² at the true C and the fitted C lies well within its error.
  const FitResult fit = fit_C(problem(50, 200, 0.999, 0.0), synthetic());
  INFO("C = " << fit.C << " ± " << fit.C_err << ", chi2 = " << fit.chi2);
  CHECK(fit.problem.N == 50);
  CHECK(fit.problem.L == 200.0);
  CHECK(std::fabs(fit.C - 20.0) < 2 * fit.C_err);
  CHECK(fit.C_err < 0.05 * fit.C);
  CHECK(fit.chi2 <= 40 * 0.25 * 1.001);
  CHECK(fit.bins_used == 40);
  CHECK(fit.dof == 39);
}

TEST_CASE("Bins without an error bar are skipped and a profile without any is refused", "[fit]") {
  DensityProfile md = synthetic();
  md.n_err[3] = 0;
  CHECK(fit_C(problem(50, 200, 0.999, 0.0), md).bins_skipped == 1);
  for (auto& s : md.n_err) s = 0;
  CHECK_THROWS_AS(fit_C(problem(50, 200, 0.999, 0.0), md), std::invalid_argument);
  CHECK_THROWS_AS(knudsen::runs::read_md_result(kSynthetic + ".missing"), knudsen::UsageError);
}

TEST_CASE("An unweighted fit also recovers C, with its error from the residuals", "[fit]") {
  const FitResult fit = fit_C(problem(50, 200, 0.999, 0.0), synthetic(), FitWeights::Uniform);
  INFO("C = " << fit.C << " ± " << fit.C_err << ", rms residual " << fit.rms_residual);
  CHECK(fit.weights == FitWeights::Uniform);
  CHECK(std::fabs(fit.C - 20.0) < 3 * fit.C_err);
  CHECK(fit.C_err == fit.C_err_scaled);
  CHECK(fit.bins_used == 40);
}
