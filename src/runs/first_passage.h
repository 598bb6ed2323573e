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

}  // namespace knudsen::runs
