#pragma once
// Leave-one-out (jackknife) errors over an md run's replicas, for estimates that are nonlinear in
// the profile (the fitted C): the estimate is made again on the run with each replica left out,
// and its variance is (R - 1)/R * sum_j (theta_j - mean)^2. Fitting each replica alone would
// fit R noisy profiles whose bias differs from the merged one; leaving one out keeps each
// estimate as close to the merged run as the scatter allows.
#include <functional>
#include <vector>

#include "runs/result_json.h"

namespace knudsen::runs {

// The merged density profile of `m` (read with MdContent::Profiles, paper's units) without
// replica `left_out` of `records` (the same run read with MdContent::Records). Each bin is
// rescaled by that replica's share of the bin's time integral and of the averaging time, so
// the bins' widths and the units are those of the profile.
std::vector<double> density_without(const MdResult& m, const std::vector<ReplicaRecord>& records,
                                    int left_out);

// Replica j's own profile, in the paper's units: each bin of the merged profile `m` rescaled by
// that replica's share of the bin's sums (density and E_exch per its own averaging time, T by
// its own <v^2> - <v>^2 over the merged one). T is NaN where the replica never visited the
// bin; T and E are NaN and 0 for a result read without them.
struct ReplicaProfile {
  std::vector<double> n, T, E;
};
ReplicaProfile replica_profile(const MdResult& m, const std::vector<ReplicaRecord>& records, int j);

// The estimate made on the density profile without each replica in turn (density_without).
std::vector<double> leave_one_out(
    const MdResult& m, const std::vector<ReplicaRecord>& records,
    const std::function<double(const std::vector<double>&)>& estimate);

// sqrt((R - 1)/R * sum_j (theta_j - mean)^2); NaN with fewer than two values.
double jackknife_error(const std::vector<double>& leave_one_out);

}  // namespace knudsen::runs
