#pragma once
// First-passage times over replicas, some of them censored: the Kaplan-Meier estimate of the
// survival function, its median with a confidence interval, and a lower bound where the median
// is not reached.
//
// Each replica gives a time and whether the passage was seen then (an event) or not by then
// (censored: the passage, if any, comes later). The survival function S(t) = P(tau > t) is
// estimated by Kaplan-Meier, S(t) = prod over event times t_i <= t of (1 - d_i / n_i), with n_i
// the replicas still at risk (neither passed nor censored before t_i; censored at t_i counts as
// at risk) and d_i the events at t_i; its variance by Greenwood's formula,
// S(t)^2 sum d_i / (n_i (n_i - d_i)). The median is the first event time with S <= 1/2, and its
// interval (Brookmeyer and Crowley, Biometrics 38, 29 (1982)) the times where
// |S(t) - 1/2| <= z sqrt(Var S(t)), z = 1.96 for 95%. When S stays above 1/2 up to the last
// observation, the median is only known to exceed that time.
#include <vector>

#include "engine/system.h"
#include "runs/summaries.h"

namespace knudsen::runs {

struct Passage {
  double time = 0;
  bool seen = false;  // false: censored at `time`
};

struct SurvivalStep {
  double t = 0;     // an event time
  int at_risk = 0;  // n_i
  int events = 0;   // d_i
  double S = 1;     // S just after t
  double se = 0;    // Greenwood's standard error of S (0 where S = 0)
};

std::vector<SurvivalStep> kaplan_meier(const std::vector<Passage>& passages);

struct MedianPassage {
  int replicas = 0, seen = 0;
  bool known = false;      // the median was reached
  double median = 0;       // when known
  double lower = 0;        // the interval's lower end (when known)
  double upper = 0;        // its upper end; +inf when it is not bounded by the observations
  double lower_bound = 0;  // when not known: the median exceeds this (the last observation)
};

MedianPassage median_passage(const std::vector<Passage>& passages, double z = 1.96);

// The state a run reached from the homogeneous start, measured after each replica's clustering
// time alone: the dilute window's density and temperature and S (the summaries of
// runs/summaries.h over the batches that start at or after tau_c, so with the same errors and
// convergence rules as the run's own), and the fraction of that time with k >= 2. The gas count
// keeps its times at each k for the whole run only, so that fraction is bracketed: of a
// replica's time at k >= 2, at most tau_c lies before tau_c, so the time after it lies in
// [max(0, H - tau_c), min(H, T - tau_c)] (H its time at k >= 2, T its run); the bracket is pooled
// over the replicas. Replicas that did not cluster, or clustered within their last batch, are
// left out.
struct AfterClustering {
  int replicas = 0;
  double time_t0 = 0;  // summed over those replicas
  Summary dilute_n, plateau_T, spread_S;
  double high_lo = 0, high_hi = 0;  // the bracket of the fraction with k >= 2
};
AfterClustering after_clustering(const std::vector<ReplicaRecord>& records, const engine::System& s,
                                 double bin);

}  // namespace knudsen::runs
