#pragma once
// Time-averaged profiles and their standard errors from the batches of an ExactProfile.
//   n(x)      = (integral of the number of rods in the bin dt) / (averaging time * bin width)
//   u(x)      = <v>, T(x) = <v^2> - <v>^2 (the paper's definition with m = k_B = 1), the
//               averages weighted by the time the rods spend in the bin
//   E_exch(x) = kinetic energy gained by right partners / (averaging time * bin width)
// Errors: n and E_exch are means of the batch values; u and T are ratios of batch sums and get
// the error of their linearisation (delta method) on the batch series. Each series goes through
// blocking_error, so the errors hold under the long correlations of the cluster's expansions.
#include <vector>

#include "observers/blocking.h"
#include "observers/exact_profile.h"

namespace knudsen::observers {

struct ProfileStatistics {
  std::vector<double> x, n, n_err, u, u_err, T, T_err, E, E_err;
  // How many bins' error estimates reached the blocking plateau (bins never visited excluded).
  int bins_considered = 0, n_converged = 0, T_converged = 0, E_converged = 0;
  int batches = 0;
  double batch_length = 0;
};

ProfileStatistics profile_statistics(const ExactProfile& profile);

// The velocity moments of a region from its per-batch sums (bins added together): the mean
// velocity u and the temperature T as ratios of the summed integrals, with the blocking errors
// of their linearisations.
struct VelocityMoments {
  double u = 0, T = 0;
  BlockingResult u_err, T_err;
};
VelocityMoments velocity_moments(const std::vector<BinSums>& per_batch);

}  // namespace knudsen::observers
