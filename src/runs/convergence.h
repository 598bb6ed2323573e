#pragma once
// How a run's summaries converge with averaging time: the summaries of nested prefixes of the
// run, the first b batches of every replica for b = B, B/sqrt(2), B/2, ... (B the batches each
// replica holds), each computed as meta.observables computes the whole run's
// (observable_summary), and the slope of each error against the averaging time on log-log axes,
// -1/2 for an error that falls as 1/sqrt(t).
#include <string>
#include <vector>

#include "engine/system.h"
#include "runs/ensemble.h"
#include "runs/summaries.h"

namespace knudsen::runs {

// The quantities followed: the window's density and temperature and S.
const std::vector<std::string>& convergence_names();

// The prefix lengths in batches, ascending and distinct: round(B 2^(-k/2)) down to min_batches.
std::vector<int> prefix_lengths(int batches, int min_batches = 2);

struct PrefixSummaries {
  int batches = 0;
  double averaged_time = 0;          // summed over the replicas, time units
  std::vector<Summary> observables;  // in the order of convergence_names()
};
// Every prefix of prefix_lengths(B), B the fewest batches any replica holds.
std::vector<PrefixSummaries> prefix_summaries(const std::vector<ReplicaRecord>& records,
                                              const engine::System& s, double bin);

// The slope of a quantity's blocking (or replica) error against the averaging time, over the
// prefixes of at least kSlopeMinBatches batches: shorter ones give blocking too few blocks to see
// correlations of a few batches, and their blocking errors are biased low.
constexpr int kSlopeMinBatches = 64;
double error_slope(const std::vector<PrefixSummaries>& prefixes, std::size_t quantity,
                   bool replicas);

// The least-squares slope of log y against log x over the points with both positive and finite
// (NaN with fewer than two).
double log_slope(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace knudsen::runs
