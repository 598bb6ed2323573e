#pragma once
// The distributions of a run's recorded expansions (observers/expansions.h) over all its
// replicas, and how much of the dilute window's density and of S the expansions carry. The
// distributions are those of each replica's listed sample (every stride-th expansion,
// observers/expansion_digest.h); the counts are of all.
//   depth     each expansion's largest depth D (those still open at the end included: their
//             depth so far is a lower bound);
//   duration  each closed expansion's duration (the open ones are left out, and counted);
//   waiting   the time from an expansion's start back to the previous one's in the same replica
//             (the time before a replica's first is censored and left out).
// Each distribution is given as its survival function, P(X >= x) at every sorted value, so its
// tail shows on log axes without any binning. For memoryless expansions the waiting times would
// be exponential with the mean T / count (T the averaging time summed over replicas).
//
// Carried share: the batches of a replica (runs/summaries.h) overlapping an expansion at least as
// deep as a depth (one of kDepthMarks) are marked; the share of the averaging time, of the window's
// occupation (its density) and of S that the marked batches hold, summed over replicas. A share of
// the density above the share of time is the excess the expansions bring into the window. It is
// coarse by a batch length at each end of every expansion.
#include <vector>

#include "runs/ensemble.h"

namespace knudsen::runs {

struct Survival {
  std::vector<double> x, p;  // ascending values and the fraction of the sample >= each
};
Survival survival(std::vector<double> sample);

struct CarriedShare {
  double depth = 0;  // expansions deeper than this
  int expansions = 0;
  double time = 0, density = 0, spread = 0;  // shares of the whole run's
};
CarriedShare carried_share(const std::vector<ReplicaRecord>& records, double depth);

struct ExpansionStatistics {
  Survival depth, duration, waiting;
  int count = 0, open = 0, listed = 0;  // all expansions, the open ones, the listed ones
  double averaged_time = 0;             // summed over replicas, time units
  double mean_waiting = 0;              // averaged_time / count (NaN without expansions)
};
ExpansionStatistics expansion_statistics(const std::vector<ReplicaRecord>& records);

}  // namespace knudsen::runs
