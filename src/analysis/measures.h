#pragma once
// The physical quantities the checks and the report read off a profile. All lengths in d,
// densities in 1/d, temperatures in T0.
#include <optional>
#include <string>
#include <vector>

#include "analysis/run_data.h"
#include "runs/observables.h"

namespace knudsen::analysis {

struct Estimate {
  double value = 0, err = 0;
  // false when the run's own summary says the error is not established (runs/summaries.h);
  // `why` then says why
  bool converged = true;
  std::string why = {};
};

// The run's summary of an observable (runs/summaries.h: "dilute_n" in 1/d, "plateau_T" in T0,
// "spread_S" in rods, "exch_peak_x" in d) from meta.observables: the value, its error (the
// larger of blocking and replica scatter) and whether it converged. A result without that
// summary gives, for dilute_n and plateau_T, the profile's window mean, else NaN; either way
// not converged.
Estimate md_summary(const runs::MdResult& m, const std::string& name);

// The fitted C of a `hydro --fit` result, its one error (meta.fit.C_err: the jackknife over the
// MD replicas, commands/hydro.cpp) and whether it is settled (meta.fit.converged: the profile's
// S converged and the fit inside its bracket). A model whose C was given has no fit: NaN error,
// not converged.
Estimate fitted_C(const ModelData& h);

// The Knudsen-gas predictions for the region next to the hot wall: one rod spread over the free
// length, ñ = 1/(L/d - (N - 1)) (Eq. (17)), and footnote 27's temperature
// [1 - (1 - e)/2]^{2(N-1)}, with its leading-order ambiguity |a - (1 + a²)/2| (a returning speed
// ratio a gives T = (1 + a²)/2 exactly, which equals a only to first order in 1 - a).
double commuter_density(const System& s);
// The same for the rod's centre, which ranges over L/d - N when the cluster is close packed.
double commuter_centre_density(const System& s);
double footnote27_temperature(const System& s);
double footnote27_ambiguity(const System& s);

// The dilute region, in units of d (its one definition: runs/observables.h).
using runs::Window;
inline Window dilute_window(const System& s) {
  return runs::dilute_window_in_d(s);
}

// Mean over the window's bins; the error is the largest bin error, since every bin there sees the
// same single rod and the bin errors are fully correlated.
Estimate window_mean(const std::vector<double>& x, const std::vector<double>& v,
                     const std::vector<double>& err, Window w);

// The largest |v| over the window's bins, with the largest bin error there.
Estimate window_largest_magnitude(const std::vector<double>& x, const std::vector<double>& v,
                                  const std::vector<double>& err, Window w);

// ∫ñ dx̃: a sum over MD bins, the trapezoid rule over a model's samples. The MD error adds the
// bin errors linearly (the bins are correlated, so this bounds the true error).
Estimate md_mass(const MdResult& m);
double model_mass(const ModelData& m);

// The spread of the cluster towards the hot wall: the number of rods, beyond the commuter's
// uniform share, found to the left of the close-packed boundary x̃1,
//   S = ∫_0^{x̃1} (ñ - ñ_K) dx̃,   ñ_K = commuter_density.
// A close-packed immobile cluster has S = 0; S is the width (in d) of a close-packed slab
// holding the same rods, the transition-width measure of the report. The MD value is the run's
// summary spread_S (runs/summaries.h, read by md_summary), with its errors.
double model_spread(const ModelData& m);

// First bin centre, scanning from the hot wall, where ñ reaches `level`; nullopt if never.
std::optional<double> first_reaching(const std::vector<double>& x, const std::vector<double>& n,
                                     double level);

// The boundary region of a density profile: from where ñ, scanning from the hot wall, first
// reaches 10 % of its rise from the dilute window's mean to the profile's largest value, to
// where it first reaches 90 % (linear interpolation between bin centres); NaN ends if the profile
// never rises. Its length is the width of the transition's density half.
Window rise_region(const std::vector<double>& x, const std::vector<double>& n, Window dilute);
// The same for the temperature's fall from the dilute window's mean to the profile's least
// value: from its 90 % level to its 10 % level; the width of the transition's temperature half.
Window fall_region(const std::vector<double>& x, const std::vector<double>& T, Window dilute);

// The boundary region between the gas and the cluster of an MD run: its density profile's
// rise_region (tolerances.h judges positions at the cluster's edge against it).
Window boundary_region(const MdResult& m);

// Position of the largest E_exch.
double argmax_position(const std::vector<double>& x, const std::vector<double>& v);

// The largest x̃_CM of the trace and its bound L/d - (N - 1)/2.
double max_x_cm(const MdResult& m);
double x_cm_bound(const System& s);

// Linear interpolation of (x, v) at xq (clamped to the ends); x increasing.
double interpolate(const std::vector<double>& x, const std::vector<double>& v, double xq);

}  // namespace knudsen::analysis
