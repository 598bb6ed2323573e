#include "models/fit_c.h"

#include <cmath>

#include "approx.h"
#include "common/error.h"
#include "hydro_fixtures.h"
#include "runs/result_json.h"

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

namespace {
// The model's own bin averages at C on 40 bins of 5 rod lengths (N = 50, L/d = 200), each given
// the error bar `sigma` (relative to the bin's density when `relative`).
DensityProfile model_profile(double C, double sigma, bool relative) {
  std::vector<double> centres, edges;
  for (int i = 0; i < 40; ++i) centres.push_back(2.5 + 5.0 * i);
  const auto n = bin_averaged_density(problem(50, 200, 0.999, C), bin_edges(centres, 200));
  DensityProfile md{centres, n, n};
  for (auto& s : md.n_err) s = relative ? sigma * s : sigma;
  return md;
}
}  // namespace

TEST_CASE("The fit inverts the model: a profile made from it at a known C gives that C back",
          "[fit]") {
  for (double C : {3.0, 20.0, 300.0, 5000.0}) {
    const FitResult fit = fit_C(problem(50, 200, 0.999, 0.0), model_profile(C, 0.01, true));
    INFO("made at C = " << C << ", fitted " << fit.C << " ± " << fit.C_err << ", chi2 "
                        << fit.chi2);
    CHECK(fit.C == approx(C, 1e-7));
    CHECK(fit.chi2 < 1e-10);
    CHECK_FALSE(fit.at_bound);
  }
}

TEST_CASE("The error of C from the normal equations is the linearised error in C itself", "[fit]") {
  // 1/σ_C² = Σ (∂ñ_i/∂C / σ_i)², the derivative taken here in C by central differences, where
  // the fit takes it in ln C: the two agree to the differences' truncation error.
  const double C = 20, sigma = 0.002;
  const DensityProfile md = model_profile(C, sigma, false);
  const FitResult fit = fit_C(problem(50, 200, 0.999, 0.0), md);
  const auto edges = bin_edges(md.x, 200);
  const double h = 1e-3;
  const auto up = bin_averaged_density(problem(50, 200, 0.999, C * (1 + h)), edges);
  const auto down = bin_averaged_density(problem(50, 200, 0.999, C * (1 - h)), edges);
  double info = 0;
  for (size_t i = 0; i < up.size(); ++i)
    info += std::pow((up[i] - down[i]) / (2 * h * C) / sigma, 2);
  INFO("normal equations: " << fit.C_err << ", in C: " << 1 / std::sqrt(info));
  CHECK(fit.C_err == approx(1 / std::sqrt(info), 1e-5));
  SECTION("and it predicts how far C moves when the profile is displaced by one error bar") {
    // A profile displaced along the model's own derivative by σ_C moves the fit by σ_C.
    DensityProfile shifted = md;
    for (size_t i = 0; i < up.size(); ++i)
      shifted.n[i] += fit.C_err * (up[i] - down[i]) / (2 * h * C);
    const FitResult moved = fit_C(problem(50, 200, 0.999, 0.0), shifted);
    INFO("moved from " << fit.C << " to " << moved.C << ", sigma_C " << fit.C_err);
    CHECK(moved.C - fit.C == approx(fit.C_err, 0.02));
  }
}

TEST_CASE("A profile sharper than any the model makes runs the fit to its bound, which it says",
          "[fit]") {
  SECTION("a packed cluster with one commuter's density before it wants a C above the bracket") {
    DensityProfile md = model_profile(20, 0.01, true);
    for (size_t i = 0; i < md.x.size(); ++i) md.n[i] = md.x[i] < 150 ? 1.0 / 150 : 1.0;
    const FitResult fit = fit_C(problem(50, 200, 0.999, 0.0), md, FitWeights::Uniform);
    INFO("C = " << fit.C << ", chi2 " << fit.chi2);
    CHECK(fit.at_bound);
    CHECK(fit.C == approx(fit.C_hi, 1e-12));
    CHECK(to_json(fit).at("at_bound") == true);
  }
  SECTION("a profile made inside the bracket is not at its bound") {
    CHECK_FALSE(fit_C(problem(50, 200, 0.999, 0.0), model_profile(20, 0.01, true)).at_bound);
  }
}
