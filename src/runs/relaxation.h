#pragma once
// Relaxation from a run's start: how long each observable of runs/summaries.h takes to reach its
// steady value after the initial condition (a packed cluster at rest, or the paper's
// homogeneous start). It reads a run whose averaging began at t = 0 (transient 0), made of many
// independent replicas:
//   windows  the batches [0, 1), [1, 2), [2, 4), [4, 8), ... of every replica (each window twice
//            the last, so that one log axis spans the first batch to the whole run); a
//            replica's value over a window is its summary over those batches alone
//            (replica_values with a batch range), and the window's value is the mean over the
//            replicas with the standard error of that mean, s / sqrt(R): replicas are
//            independent, so no correlation within a run enters the error;
//   fit      y(t) = y_inf + A exp(-(t / tau)^beta), each window compared with the model's
//            average over it, weighted by its error: beta = 1 is a plain exponential, beta > 1
//            a relaxation that waits before it starts (the packed cluster must first loosen),
//            beta < 1 one with a long tail. For each (tau, beta) of a grid (tau log-spaced from
//            a tenth of a batch to ten run lengths, beta from 1/2 to 4) y_inf and A follow by
//            linear least squares; the best point minimises chi^2, and the accepted region is
//            where chi^2 stays within chi^2_min + kRegionChi2 max(1, chi^2_red) (two standard
//            errors, Birge-scaled: a relaxation that no such curve follows widens it). tau is the
//            time to fall to 1/e of the amplitude.
// The rule that decides a scene's transient: the time the fitted deviation takes to fall to
// exp(-kTransientTaus) of its amplitude, tau kTransientTaus^(1/beta) (5 tau for an exponential),
// at the upper end of the accepted region, for the slowest observable. An observable with no
// significant amplitude (|A| < kSignificant sigma_A) has relaxed within its first window; one
// whose region reaches the grid's top in tau has not relaxed within the run.
#include <string>
#include <vector>

#include "runs/ensemble.h"

namespace knudsen::runs {

constexpr double kTransientTaus = 5, kSignificant = 3, kRegionChi2 = 4;

struct RelaxationWindow {
  double t_lo = 0, t_hi = 0;  // time since the start, time units
  double mean = 0, error = 0;
  int replicas = 0;
};

struct RelaxationFit {
  double tau = 0, tau_lo = 0, tau_hi = 0;  // time units
  double beta = 1;
  double relax_lo = 0, relax_hi = 0;  // tau kTransientTaus^(1/beta) over the accepted region
  double y_inf = 0, amplitude = 0, amplitude_err = 0;
  double chi2 = 0;
  int dof = 0;
  // resolved: a significant amplitude and an interval inside the grid; else relaxed_at_once
  // (no significant amplitude) or not_relaxed (tau's interval reaches the grid's top).
  // unfittable: fewer than five windows with an error (an observable that is exactly constant
  // in most of them, such as the dilute density of a packed start that has not yet spread):
  // no fit, and no transient asked (NaN).
  bool resolved = false, relaxed_at_once = false, not_relaxed = false, unfittable = false;
  // The transient this observable asks for: relax_hi when resolved, the first window's end
  // when relaxed at once, infinity when not relaxed.
  double transient_needed = 0;
};

struct Relaxation {
  std::string observable;
  std::vector<RelaxationWindow> windows;
  RelaxationFit fit;
};

// The windows of `name` (one of summary_names()) over the records, which must all have the
// same batch length and count (at least 2 replicas).
std::vector<RelaxationWindow> relaxation_windows(const std::vector<ReplicaRecord>& records,
                                                 const engine::System& s, double bin,
                                                 const std::string& name);

// The fit over the windows with finite, positive errors; `batch` sets the grid's bottom and
// `run` (the replicas' length) its top.
RelaxationFit fit_relaxation(const std::vector<RelaxationWindow>& windows, double batch,
                             double run);

// The fit's average over a window (y_inf when it relaxed at once).
double fitted_window_mean(const RelaxationFit& fit, const RelaxationWindow& w);

Relaxation relaxation(const std::vector<ReplicaRecord>& records, const engine::System& s,
                      double bin, const std::string& name);

}  // namespace knudsen::runs
