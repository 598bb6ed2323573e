#include "models/fit_c.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_min.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/output.h"
#include "models/exact_solution.h"
#include "models/gsl_brent.h"
#include "models/normal_equations.h"

namespace knudsen::models {

std::vector<double> bin_edges(const std::vector<double>& c, double L) {
  std::vector<double> e(c.size() + 1);
  for (size_t i = 1; i < c.size(); ++i) e[i] = 0.5 * (c[i - 1] + c[i]);
  e.front() = std::max(0.0, c.front() - (e[1] - c.front()));
  e.back() = std::min(L, c.back() + (c.back() - e[c.size() - 1]));
  return e;
}

std::vector<double> bin_averaged_density(const HydroProblem& pb, const std::vector<double>& edges) {
  const ExactSolution sol(pb);
  std::vector<double> out(edges.size() - 1);
  double m_lo = sol.mass_left_of(edges[0]);
  for (size_t i = 0; i + 1 < edges.size(); ++i) {
    const double m_hi = sol.mass_left_of(edges[i + 1]);
    out[i] = (m_hi - m_lo) / (edges[i + 1] - edges[i]);
    m_lo = m_hi;
  }
  return out;
}

FitResult fit_C(const HydroProblem& pb, const DensityProfile& md, FitWeights weights) {
  if (md.x.size() < 2 || md.n.size() != md.x.size() || md.n_err.size() != md.x.size())
    throw std::invalid_argument("profile x, n, n_err must have one equal length >= 2");
  if (!std::is_sorted(md.x.begin(), md.x.end()))
    throw std::invalid_argument("profile x must be increasing");
  if (pb.model == Model::Vdw && static_cast<double>(pb.N) >= pb.L)
    throw std::invalid_argument("its N must be < L/d for the vdw model");

  // All bins are averaged over their edges; only those with a usable error bar enter χ².
  const auto edges = bin_edges(md.x, pb.L);
  FitResult fit;
  fit.weights = weights;
  const bool uniform = weights == FitWeights::Uniform;
  std::vector<size_t> used;
  std::vector<double> sigma(md.x.size(), 1.0);
  for (size_t i = 0; i < md.x.size(); ++i) {
    if ((uniform || md.n_err[i] > 0) && std::isfinite(md.n[i]) && edges[i + 1] > edges[i])
      used.push_back(i);
    if (!uniform) sigma[i] = md.n_err[i];
  }
  fit.bins_skipped = static_cast<long long>(md.x.size() - used.size());
  if (used.size() < 2) throw std::invalid_argument("fewer than 2 bins have n_err > 0");
  auto model_of = [&](double C) {
    HydroProblem q = pb;
    q.C = C;
    return bin_averaged_density(q, edges);
  };
  auto chi2_of = [&](double lnC) {
    const auto m = model_of(std::exp(lnC));
    double s = 0;
    for (size_t i : used) s += std::pow((md.n[i] - m[i]) / sigma[i], 2);
    return s;
  };

  // A coarse scan over 10 decades brackets the minimum; Brent refines it in ln C.
  constexpr double kCLo = 1e-4, kCHi = 1e6;
  const double lo = std::log(kCLo), hi = std::log(kCHi);
  const int grid = 41;
  int best = 0;
  std::vector<double> val(grid);
  for (int k = 0; k < grid; ++k) {
    val[k] = chi2_of(lo + (hi - lo) * k / (grid - 1));
    if (val[k] < val[best]) best = k;
  }
  double lnC = lo + (hi - lo) * best / (grid - 1);
  if (best > 0 && best < grid - 1) {
    gsl_function F = gsl_callback(chi2_of);
    gsl_error_handler_t* old = gsl_set_error_handler_off();
    gsl_min_fminimizer* m = gsl_min_fminimizer_alloc(gsl_min_fminimizer_brent);
    const double a = lo + (hi - lo) * (best - 1) / (grid - 1),
                 b = lo + (hi - lo) * (best + 1) / (grid - 1);
    if (gsl_min_fminimizer_set_with_values(m, &F, lnC, val[best], a, val[best - 1], b,
                                           val[best + 1]) == GSL_SUCCESS) {
      for (int it = 0; it < 100; ++it) {
        gsl_min_fminimizer_iterate(m);
        if (gsl_min_test_interval(gsl_min_fminimizer_x_lower(m), gsl_min_fminimizer_x_upper(m),
                                  1e-10, 0) != GSL_CONTINUE)
          break;
      }
      lnC = gsl_min_fminimizer_x_minimum(m);
    }
    gsl_min_fminimizer_free(m);
    gsl_set_error_handler(old);
  }

  // The scan's best point at either end of its range: the minimum lies beyond the bracket.
  fit.at_bound = best == 0 || best == grid - 1;
  fit.C_lo = kCLo;
  fit.C_hi = kCHi;

  // The normal equations in ln C around the optimum: a Gauss–Newton step (which polishes the
  // minimum Brent found, accepted only where it lowers χ²) and (JᵀJ)⁻¹, the variance of ln C.
  const double h = 1e-4;
  auto linearise = [&](double at) {
    const auto up = model_of(std::exp(at + h)), down = model_of(std::exp(at - h)),
               mid = model_of(std::exp(at));
    Eigen::MatrixXd J(static_cast<Eigen::Index>(used.size()), 1);
    Eigen::VectorXd r(static_cast<Eigen::Index>(used.size()));
    for (size_t k = 0; k < used.size(); ++k) {
      const size_t i = used[k];
      J(static_cast<Eigen::Index>(k), 0) = (up[i] - down[i]) / (2 * h) / sigma[i];
      r(static_cast<Eigen::Index>(k)) = (md.n[i] - mid[i]) / sigma[i];
    }
    return solve_normal_equations(J, r);
  };
  NormalEquations ne = linearise(lnC);
  if (!fit.at_bound) {
    for (int it = 0; it < 5 && ne.regular && std::fabs(ne.step(0)) > 1e-12; ++it) {
      const double next = lnC + ne.step(0);
      if (!(next > lo && next < hi) || !(chi2_of(next) < chi2_of(lnC))) break;
      lnC = next;
      ne = linearise(lnC);
    }
  }

  fit.C = std::exp(lnC);
  fit.problem = pb;
  fit.problem.C = fit.C;
  fit.bins_used = static_cast<long long>(used.size());
  fit.dof = fit.bins_used - 1;
  fit.chi2 = chi2_of(lnC);
  fit.chi2_reduced = fit.dof > 0 ? fit.chi2 / fit.dof : 0;
  // σ_C = C σ_lnC to first order.
  fit.C_err = ne.regular ? fit.C * std::sqrt(ne.covariance(0, 0)) : INFINITY;
  fit.C_err_scaled = fit.C_err * std::sqrt(std::max(fit.chi2_reduced, 0.0));
  // Unit weights carry no scale of their own: only the residuals say how well C is fixed.
  if (uniform) fit.C_err = fit.C_err_scaled;
  const auto at = model_of(fit.C);
  double rss = 0;
  for (size_t i : used) rss += std::pow(md.n[i] - at[i], 2);
  fit.rms_residual = std::sqrt(rss / static_cast<double>(used.size()));
  return fit;
}

nlohmann::json to_json(const FitResult& f) {
  return {{"C", f.C},
          {"at_bound", f.at_bound},
          {"C_bracket", {f.C_lo, f.C_hi}},
          {"C_err_fit", number_or_null(f.C_err)},
          {"C_err_scaled", number_or_null(f.C_err_scaled)},
          {"weights", f.weights == FitWeights::Uniform ? "uniform" : "errors"},
          {"chi2", f.chi2},
          {"chi2_reduced", f.chi2_reduced},
          {"rms_residual", f.rms_residual},
          {"bins_used", f.bins_used},
          {"bins_skipped", f.bins_skipped},
          {"dof", f.dof},
          {"N", f.problem.N},
          {"L_over_d", f.problem.L},
          {"epsilon", f.problem.epsilon},
          {"model", model_name(f.problem.model)}};
}

}  // namespace knudsen::models
