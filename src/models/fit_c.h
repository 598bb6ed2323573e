#pragma once
// The fit of the model's one free parameter C to an MD density profile: least squares over the
// bins, χ²(C) = Σ [(ñ_MD - ñ_model)/σ]², where ñ_model is the closed-form density averaged over
// each bin (the mass between the bin edges over its width). With FitWeights::Errors σ is the
// MD's n_err and bins with n_err <= 0 are skipped. With FitWeights::Uniform σ = 1 for every
// bin: when the model cannot follow the data to within their error bars (a reduced χ² far above
// 1), error weights only pick out the bins where the MD is most precise, not those where the
// model is meant to hold, and the unweighted fit is the one that matches the profile's shape.
// C_err_scaled multiplies C_err by sqrt(reduced χ²) (the Birge ratio), the usual error of a fit
// whose residuals exceed its weights.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "models/hydro_model.h"

namespace knudsen::models {

struct MdProfile {
  std::string path;
  std::vector<double> x, n, n_err;  // bin centres in d, densities in 1/d
  std::optional<long long> N;       // the run's parameters from meta.params, when present
  std::optional<double> L, d, e;
};

// Reads the "profile" of a `knudsen md` JSON; throws std::invalid_argument saying what is wrong.
MdProfile read_md_profile(const std::string& path);

enum class FitWeights { Errors, Uniform };

struct FitResult {
  double C = 0, C_err = 0;  // best C and its standard error from the weights
  double C_err_scaled = 0;
  FitWeights weights = FitWeights::Errors;
  double chi2 = 0, chi2_reduced = 0, rms_residual = 0;
  long long bins_used = 0, bins_skipped = 0, dof = 0;
  HydroProblem problem;  // the scene the fit was made in (the MD run's own N, L/d, e)
};

// `base` gives the model and the scene parameters that the MD file does not state.
FitResult fit_C(const HydroProblem& base, const MdProfile& md,
                FitWeights weights = FitWeights::Errors);

// Bin averages of the closed-form ñ over [edges[i], edges[i+1]].
std::vector<double> bin_averaged_density(const HydroProblem& pb, const std::vector<double>& edges);

// Bin edges halfway between centres, the outer ones mirrored and clipped to [0, L].
std::vector<double> bin_edges(const std::vector<double>& centres, double L);

nlohmann::json to_json(const FitResult& fit);

}  // namespace knudsen::models
