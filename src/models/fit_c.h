#pragma once
// The fit of the model's one free parameter C to an MD density profile: least squares over the
// bins, χ²(C) = Σ [(ñ_MD - ñ_model)/σ]², where ñ_model is the closed-form density averaged over
// each bin (the mass between the bin edges over its width). With FitWeights::Errors σ is the
// MD's n_err and bins with n_err <= 0 are skipped. With FitWeights::Uniform σ = 1 for every
// bin: when the model cannot follow the data to within their error bars (a reduced χ² far above
// 1), error weights only pick out the bins where the MD is most precise, not those where the
// model is meant to hold, and the unweighted fit is the one that matches the profile's shape.
// C and C_err come from the normal equations of the fit linearised in ln C around the minimum
// (models/normal_equations.h). C_err_scaled multiplies C_err by sqrt(reduced χ²) (the Birge ratio),
// the usual error of a fit whose residuals exceed its weights.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "models/hydro_model.h"

namespace knudsen::models {

// The MD density profile a fit reads, in the paper's units: bin centres x̃ (increasing), ñ and
// its standard errors (runs/result_json.h reads them from an md result).
struct DensityProfile {
  std::vector<double> x, n, n_err;
};

enum class FitWeights { Errors, Uniform };

struct FitResult {
  double C = 0, C_err = 0;  // best C and its standard error from the weights
  double C_err_scaled = 0;
  // The scan of C over [C_lo, C_hi] found its least χ² at an end: the data want a C outside the
  // bracket (e.g. a profile sharper than any the model makes), and C is the bound, not a fit.
  bool at_bound = false;
  double C_lo = 0, C_hi = 0;
  FitWeights weights = FitWeights::Errors;
  double chi2 = 0, chi2_reduced = 0, rms_residual = 0;
  long long bins_used = 0, bins_skipped = 0, dof = 0;
  HydroProblem problem;  // the scene the fit was made in, C the fitted one
};

// `pb` is the MD run's scene (N, L/d, e) and the model; its C is ignored. Throws
// std::invalid_argument saying what is wrong with the profile.
FitResult fit_C(const HydroProblem& pb, const DensityProfile& md,
                FitWeights weights = FitWeights::Errors);

// Bin averages of the closed-form ñ over [edges[i], edges[i+1]].
std::vector<double> bin_averaged_density(const HydroProblem& pb, const std::vector<double>& edges);

// Bin edges halfway between centres, the outer ones mirrored and clipped to [0, L].
std::vector<double> bin_edges(const std::vector<double>& centres, double L);

nlohmann::json to_json(const FitResult& fit);

}  // namespace knudsen::models
