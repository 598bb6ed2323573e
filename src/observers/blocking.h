#pragma once
// Standard error of the mean of a correlated time series by blocking (Flyvbjerg & Petersen,
// J. Chem. Phys. 91, 461 (1989)): neighbouring values are averaged pairwise, level after level,
// until the block means are uncorrelated; the variance of the mean is then var / blocks. The
// level is chosen by the automatic test of Jonsson (Phys. Rev. E 98, 043304 (2018)): at level
// j the statistic M_j = sum_{k >= j} n_k (gamma_k / s2_k)^2, built from the lag-one
// autocovariances gamma_k, is compared with the 99% quantile of chi^2 with (levels - j)
// degrees of freedom; the first level that passes is the plateau. A plateau that needs a level
// with fewer than kMinBlocks blocks is not trusted: `converged` is then false and the error is
// the largest estimate over the trusted levels (a lower bound, flagged as such).
#include <vector>

namespace knudsen::observers {

struct BlockingResult {
  double mean = 0;
  double error = 0;  // standard error of the mean
  int level = 0;     // the blocking level used
  int blocks = 0;    // blocks at that level
  bool converged = false;
};

constexpr int kMinBlocks = 16;

// Uses the last 2^floor(log2(n)) values of the series for the error; the mean uses all of them.
BlockingResult blocking_error(const std::vector<double>& series);

}  // namespace knudsen::observers
