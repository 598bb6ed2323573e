#include "observers/blocking.h"

#include <gsl/gsl_cdf.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace knudsen::observers {

namespace {

// The 99% quantile of chi^2 with k degrees of freedom, k < 64 (a series has fewer than 2^64
// values). Every bin's blocking test asks for it at every level, thousands of times per run, and
// GSL inverts the distribution function anew at each call.
double chisq_99(int k) {
  static const std::array<double, 64> quantile = [] {
    std::array<double, 64> q{};
    for (int j = 1; j < 64; ++j) q[j] = gsl_cdf_chisq_Pinv(0.99, j);
    return q;
  }();
  return quantile[k];
}

}  // namespace

BlockingResult blocking_error(const std::vector<double>& series) {
  BlockingResult r;
  const size_t n_all = series.size();
  if (n_all == 0) return r;
  long double sum = 0;
  for (double x : series) sum += x;
  r.mean = static_cast<double>(sum / n_all);
  int d = 0;
  while ((size_t{2} << d) <= n_all) ++d;  // 2^d <= n_all < 2^(d+1)
  ++d;
  if ((size_t{1} << d) > n_all) --d;
  if (d < 1) return r;
  const size_t n = size_t{1} << d;
  std::vector<double> x(series.end() - n, series.end());
  long double s = 0;
  for (double v : x) s += v;
  const double mu = static_cast<double>(s / n);

  std::vector<double> s2(d), gamma(d), nk(d);
  for (int k = 0; k < d; ++k) {
    const size_t m = x.size();
    // One pass for both sums, each taking its terms in the same order as a pass of its own: two
    // independent long double additions per value, where the latency of one was the cost.
    long double var = 0, cov = 0;
    for (size_t i = 0; i + 1 < m; ++i) {
      var += (x[i] - mu) * (x[i] - mu);
      cov += (x[i] - mu) * (x[i + 1] - mu);
    }
    if (m > 0) var += (x[m - 1] - mu) * (x[m - 1] - mu);
    s2[k] = static_cast<double>(var / m);
    gamma[k] = static_cast<double>(cov / m);
    nk[k] = static_cast<double>(m);
    for (size_t i = 0; i < m / 2; ++i) x[i] = 0.5 * (x[2 * i] + x[2 * i + 1]);
    x.resize(m / 2);
  }
  auto error_at = [&](int k) { return nk[k] > 1 ? std::sqrt(s2[k] / (nk[k] - 1)) : 0.0; };
  if (s2[0] == 0) {  // a constant series: its mean is exact
    r.error = 0;
    r.converged = true;
    r.blocks = static_cast<int>(n);
    return r;
  }
  int chosen = -1;
  for (int j = 0; j < d; ++j) {
    double M = 0;
    for (int k = j; k < d; ++k)
      if (s2[k] > 0) M += nk[k] * (gamma[k] / s2[k]) * (gamma[k] / s2[k]);
    if (M < chisq_99(d - j)) {
      chosen = j;
      break;
    }
  }
  const bool trusted = chosen >= 0 && nk[chosen] >= kMinBlocks;
  if (trusted) {
    r.level = chosen;
    r.error = error_at(chosen);
    r.converged = true;
  } else {
    for (int k = 0; k < d && nk[k] >= kMinBlocks; ++k) {
      if (error_at(k) >= r.error) {
        r.error = error_at(k);
        r.level = k;
      }
    }
    r.converged = false;
  }
  r.blocks = static_cast<int>(nk[r.level]);
  return r;
}

}  // namespace knudsen::observers
