#include "runs/convergence.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/error.h"

namespace knudsen::runs {

const std::vector<std::string>& convergence_names() {
  static const std::vector<std::string> names = {"dilute_n", "plateau_T", "spread_S"};
  return names;
}

std::vector<int> prefix_lengths(int batches, int min_batches) {
  std::vector<int> out;
  for (int k = 0;; ++k) {
    const int b = static_cast<int>(std::lround(batches * std::pow(2.0, -0.5 * k)));
    if (b < std::max(min_batches, 1)) break;
    if (out.empty() || b != out.back()) out.push_back(b);
  }
  std::reverse(out.begin(), out.end());
  return out;
}

std::vector<PrefixSummaries> prefix_summaries(const std::vector<ReplicaRecord>& records,
                                              const engine::System& s, double bin) {
  if (records.empty()) throw UsageError("a run without replicas has no prefixes");
  std::size_t B = records.front().series.window_time.size();
  for (const auto& r : records) B = std::min(B, r.series.window_time.size());
  if (B == 0) throw UsageError("the run's replicas hold no batch series (an older result)");
  std::vector<PrefixSummaries> out;
  for (int b : prefix_lengths(static_cast<int>(B))) {
    PrefixSummaries p;
    p.batches = b;
    for (const auto& r : records) p.averaged_time += b * r.batch_length;
    for (const auto& name : convergence_names())
      p.observables.push_back(observable_summary(records, s, bin, name, b));
    out.push_back(std::move(p));
  }
  return out;
}

double error_slope(const std::vector<PrefixSummaries>& prefixes, std::size_t quantity,
                   bool replicas) {
  std::vector<double> t, err;
  for (const auto& p : prefixes) {
    if (p.batches < kSlopeMinBatches) continue;
    const auto& s = p.observables.at(quantity);
    t.push_back(p.averaged_time);
    err.push_back(replicas ? s.error_replicas : s.error_blocking);
  }
  return log_slope(t, err);
}

double log_slope(const std::vector<double>& x, const std::vector<double>& y) {
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < std::min(x.size(), y.size()); ++i) {
    if (!(x[i] > 0 && y[i] > 0 && std::isfinite(x[i]) && std::isfinite(y[i]))) continue;
    const double a = std::log(x[i]), b = std::log(y[i]);
    n += 1;
    sx += a;
    sy += b;
    sxx += a * a;
    sxy += a * b;
  }
  const double den = n * sxx - sx * sx;
  if (n < 2 || !(den > 0)) return std::numeric_limits<double>::quiet_NaN();
  return (n * sxy - sx * sy) / den;
}

}  // namespace knudsen::runs
