#include "runs/summaries.h"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_errno.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

#include "common/error.h"
#include "observers/blocking.h"
#include "observers/gas_count.h"
#include "observers/profile_statistics.h"
#include "runs/observables.h"

namespace knudsen::runs {

namespace {

// The p-quantile of the F(d1, d2) distribution, by bisection of its CDF in log x. GSL's own
// inverse (gsl_cdf_fdist_Pinv) fails to converge, and aborts, for d2 below 1 or above about
// 1e5, and the effective degrees of freedom of a blocking variance reach both.
double f_quantile(double p, double d1, double d2) {
  gsl_error_handler_t* old = gsl_set_error_handler_off();
  double lo = -700, hi = 700;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (gsl_cdf_fdist_P(std::exp(mid), d1, d2) < p)
      lo = mid;
    else
      hi = mid;
  }
  gsl_set_error_handler(old);
  return std::exp(0.5 * (lo + hi));
}

}  // namespace

const std::vector<std::string>& summary_names() {
  static const std::vector<std::string> names = {"dilute_n", "plateau_T", "spread_S", "exch_peak_x",
                                                 "x_cm"};
  return names;
}

WindowBins window_bins(const engine::System& s, double bin_width, int bins) {
  const Window w = dilute_window(s);
  WindowBins r{bins, 0};
  for (int k = 0; k < bins; ++k) {
    const double lo = k * bin_width, centre = lo + 0.5 * std::min(bin_width, s.L - lo);
    if (w.contains(centre)) {
      r.first = std::min(r.first, k);
      r.last = k + 1;
    }
  }
  return r.last > r.first ? r : WindowBins{};
}

ObservableSeries observable_series(const observers::ExactProfile& p, const engine::System& s) {
  ObservableSeries o;
  const int B = p.batch_count(), K = p.bins();
  const double tb = p.batch_length();
  const WindowBins win = window_bins(s, p.bin_width(), K);
  const double x1 = s.L - (s.N - 1) * s.d, n_k = 1.0 / x1;
  const double unit = s.d > 0 ? s.d : s.L / 1000;
  for (int b = 0; b < B; ++b) {
    double t = 0, v = 0, v2 = 0, S = 0, moment = 0, best = -std::numeric_limits<double>::infinity();
    int peak = 0;
    for (int k = win.first; k < win.last; ++k) {
      const auto& x = p.batch(b, k);
      t += x.time;
      v += x.vel;
      v2 += x.vel2;
    }
    for (int k = 0; k < K; ++k) {
      const auto& x = p.batch(b, k);
      const double w = p.bin_size(k), lo = p.bin_lo(k), hi = std::min(lo + w, x1);
      if (hi > lo) S += (x.time / (tb * w) - n_k) * (hi - lo);
      moment += x.time * (lo + 0.5 * w);
      const double E = x.exchange / (tb * w);
      if (E > best) best = E, peak = k;
    }
    o.window_time.push_back(t);
    o.window_vel.push_back(v);
    o.window_vel2.push_back(v2);
    o.spread.push_back(S);
    o.exch_peak.push_back((p.bin_lo(peak) + 0.5 * p.bin_size(peak)) / unit);
    o.x_cm.push_back(moment / (tb * s.N) / unit);
  }
  return o;
}

Summary summarise(const std::vector<ReplicaValue>& reps) {
  Summary s;
  const int R = static_cast<int>(reps.size());
  s.replicas = R;
  if (R == 0) {
    s.value = s.error = s.error_blocking = s.error_replicas =
        std::numeric_limits<double>::quiet_NaN();
    s.refuse("no replicas");
    return s;
  }
  double W = 0;
  for (const auto& r : reps) W += r.weight;
  double sum_w2 = 0, var_blk = 0, nu_den = 0;
  bool plateau = true;
  for (const auto& r : reps) {
    const double w = r.weight / W;
    s.value += w * r.value;
    sum_w2 += w * w;
    const double v = w * w * r.error * r.error;
    var_blk += v;
    nu_den += r.blocks > 1 ? v * v / (r.blocks - 1) : std::numeric_limits<double>::infinity();
    plateau = plateau && r.plateau;
  }
  s.error_blocking = std::sqrt(var_blk);
  s.converged = true;
  if (!plateau)
    s.refuse("a replica's blocking estimate did not reach its plateau (or it has none)");
  if (R < 2) {
    s.error_replicas = std::numeric_limits<double>::quiet_NaN();
    s.error = s.error_blocking;
    s.refuse("one replica: no scatter to compare the blocking error with");
    return s;
  }
  // Weighted scatter of the replica values: for equal weights s^2 / R, s^2 the sample variance.
  double ss = 0;
  for (const auto& r : reps) ss += (r.weight / W) * (r.value - s.value) * (r.value - s.value);
  s.error_replicas = std::sqrt(sum_w2 * ss / (1 - sum_w2));
  // The larger of the two; the replica error alone where there is no blocking estimate.
  s.error = s.error_blocking >= s.error_replicas ? s.error_blocking : s.error_replicas;
  const double nu = var_blk > 0 ? var_blk * var_blk / nu_den : 0;
  if (var_blk == 0 && s.error_replicas == 0) return s;  // a constant: both errors exactly zero
  if (var_blk == 0 || !(nu > 0)) {
    s.refuse("the blocking error is zero while the replicas scatter");
    return s;
  }
  s.F = s.error_replicas * s.error_replicas / var_blk;
  s.F_lo = f_quantile(0.005, R - 1, nu);
  s.F_hi = f_quantile(0.995, R - 1, nu);
  // One-sided: replicas scattering less than blocking allows (F < F_lo) come from batch
  // series that are anticorrelated, where blocking bounds the error from above and the
  // larger, blocking, error is reported.
  if (s.F > s.F_hi) s.refuse("the replicas scatter more than blocking allows (rare slow events)");
  return s;
}

std::string Summary::reason() const {
  std::string out;
  for (const auto& r : reasons) out += (out.empty() ? "" : "; ") + r;
  return out;
}

// Grubbs' test over the replicas (summaries.h); unweighted, the replicas of a run being of one
// length.
void require_no_concentration(Summary& s, const std::vector<ReplicaValue>& reps) {
  const int R = static_cast<int>(reps.size());
  if (R < 4 || (s.error_replicas == 0 && s.error_blocking == 0)) return;
  double sum = 0, sum2 = 0;
  for (const auto& r : reps) sum += r.value, sum2 += r.value * r.value;
  s.G = 0;
  for (int i = 0; i < R; ++i) {
    const double x = reps[i].value, m = (sum - x) / (R - 1);
    const double var = std::max(0.0, (sum2 - x * x - (R - 1) * m * m) / (R - 2));
    const double d = std::abs(x - m);
    const double G = d == 0 ? 0 : d / std::sqrt(var * (1 + 1.0 / (R - 1)));
    if (!(G <= s.G)) s.G = G, s.furthest = reps[i].index >= 0 ? reps[i].index : i;
  }
  s.G_limit = gsl_cdf_tdist_Qinv(kConcentrationP / (2 * R), R - 2);
  if (s.G > s.G_limit)
    s.refuse("replica " + std::to_string(s.furthest) + " carries the scatter: it lies " +
             (std::isinf(s.G) ? std::string("infinitely many") : std::to_string(s.G).substr(0, 5)) +
             " of the others' deviations from their mean (limit " +
             std::to_string(s.G_limit).substr(0, 4) + "), a state the other replicas did not meet");
}

std::vector<ReplicaValue> replica_values(const std::vector<ReplicaRecord>& records,
                                         const engine::System& s, double bin,
                                         const std::string& name, int batches, int first) {
  if (batches == kAllBatches) return replica_values(records, s, bin, name, BatchMasks{});
  BatchMasks keep;
  for (const auto& r : records) {
    const int B = static_cast<int>(r.series.window_time.size());
    if (first < 0 || batches <= first || batches > B)
      throw UsageError("batches " + std::to_string(first) + " to " + std::to_string(batches) +
                       " of replica " + std::to_string(r.index) + ", which has " +
                       std::to_string(B));
    keep.emplace_back(static_cast<std::size_t>(B), 0);
    std::fill(keep.back().begin() + first, keep.back().begin() + batches, 1);
  }
  return replica_values(records, s, bin, name, keep);
}

std::vector<ReplicaValue> replica_values(const std::vector<ReplicaRecord>& records,
                                         const engine::System& s, double bin,
                                         const std::string& name, const BatchMasks& keep) {
  const bool prefix = !keep.empty();
  if (prefix && keep.size() != records.size())
    throw UsageError("a batch selection for " + std::to_string(keep.size()) + " replicas of " +
                     std::to_string(records.size()));
  std::vector<ReplicaValue> out;
  const double x1 = s.L - (s.N - 1) * s.d, unit = s.d > 0 ? s.d : s.L / 1000;
  for (std::size_t ri = 0; ri < records.size(); ++ri) {
    const auto& r = records[ri];
    const auto& ser = r.series;
    const int K = static_cast<int>(r.totals.size()), B = static_cast<int>(ser.window_time.size());
    // The batches the value is made from, in order (all of them for the whole run).
    std::vector<int> used;
    for (int b = 0; b < B; ++b)
      if (!prefix || (b < static_cast<int>(keep[ri].size()) && keep[ri][b])) used.push_back(b);
    const int nb = static_cast<int>(used.size());
    auto head = [&used](const std::vector<double>& v) {
      std::vector<double> h;
      for (int b : used) h.push_back(v[b]);
      return h;
    };
    const double T = prefix ? nb * r.batch_length : r.averaged_time;
    const WindowBins win = window_bins(s, bin, K);
    double width = 0;
    observers::BinSums window;
    for (int k = win.first; k < win.last; ++k) {
      width += std::min(bin, s.L - k * bin);
      if (!prefix) window += r.totals[k];
    }
    for (int b : used)
      if (prefix)
        window += observers::BinSums{ser.window_time[b], ser.window_vel[b], ser.window_vel2[b], 0};
    ReplicaValue v;
    v.weight = T;
    v.index = r.index;
    // The blocking estimate from the batch series (results without them: none, no plateau).
    const bool has_series = nb > 0;
    v.error = std::numeric_limits<double>::quiet_NaN();
    auto from = [&](const observers::BlockingResult& b) {
      v.error = b.error;
      v.blocks = b.blocks;
      v.plateau = b.converged;
    };
    if (name == "dilute_n") {
      // In the paper's units, 1/d.
      const double per_d = s.d > 0 ? s.d : 1.0;
      v.value = window.time * per_d / (T * width);
      if (has_series) {
        std::vector<double> z;
        for (int b : used) z.push_back(ser.window_time[b] * per_d / (r.batch_length * width));
        from(observers::blocking_error(z));
      }
    } else if (name == "plateau_T") {
      const double u = window.vel / window.time;
      v.value = (window.vel2 / window.time - u * u) / s.T0;
      v.weight = window.time;
      if (has_series) {
        std::vector<observers::BinSums> sums;
        for (int b : used)
          sums.push_back({ser.window_time[b], ser.window_vel[b], ser.window_vel2[b], 0});
        from(observers::velocity_moments(sums).T_err);
        v.error /= s.T0;
      }
    } else if (name == "x_cm") {
      if (has_series) from(observers::blocking_error(head(ser.x_cm)));
      double moment = 0;
      for (int k = 0; k < K && !prefix; ++k)
        moment += r.totals[k].time * (k * bin + 0.5 * std::min(bin, s.L - k * bin));
      v.value = moment / (r.averaged_time * s.N) / unit;
      for (int b : used)
        if (prefix) v.value += ser.x_cm[b] / nb;
    } else if (name == "spread_S" || name == "exch_peak_x") {
      const bool S = name == "spread_S";
      if (has_series) from(observers::blocking_error(head(S ? ser.spread : ser.exch_peak)));
      // The value from the replica's whole profile (for S the same as the batch mean); a
      // selection's is the mean of its batches' (for the peak, whose batches do not add up to
      // the whole run's, an estimate of the batch peak's mean, which the drift test compares).
      double acc = 0, best = -std::numeric_limits<double>::infinity();
      for (int k = 0; k < K && !prefix; ++k) {
        const double w = std::min(bin, s.L - k * bin), lo = k * bin, hi = std::min(lo + w, x1);
        const auto& t = r.totals[k];
        if (S && hi > lo) acc += (t.time / (r.averaged_time * w) - 1 / x1) * (hi - lo);
        const double E = t.exchange / (r.averaged_time * w);
        if (!S && E > best) best = E, acc = (lo + 0.5 * w) / unit;
      }
      for (int b : used)
        if (prefix) acc += (S ? ser.spread : ser.exch_peak)[b] / nb;
      v.value = acc;
    } else {
      throw UsageError("no observable summary \"" + name + "\"");
    }
    out.push_back(v);
  }
  return out;
}

Summary observable_summary(const std::vector<ReplicaRecord>& records, const engine::System& s,
                           double bin, const std::string& name, int batches,
                           const KnownGasRate* known) {
  const auto values = replica_values(records, s, bin, name, batches);
  Summary sum = summarise(values);
  // The peak's position moves by whole bins, and one replica a bin off is no rare state.
  if (name != "exch_peak_x") {
    require_no_concentration(sum, values);
    require_deep_expansions(sum, deep_expansions(records, s.t0(), batches), known, s.t0());
  }
  // Stationarity (Geweke's comparison): the first tenth of the (prefix of the) run against its
  // second half. Computed whatever else failed: a drift can sit behind any other reason.
  std::size_t B = records.empty() ? 0 : records.front().series.window_time.size();
  for (const auto& r : records) B = std::min(B, r.series.window_time.size());
  const int nb = batches == kAllBatches ? static_cast<int>(B) : batches;
  if (nb / 10 < 2) return sum;
  const Summary a = summarise(replica_values(records, s, bin, name, nb / 10, 0));
  const Summary b = summarise(replica_values(records, s, bin, name, nb, nb / 2));
  const double diff = std::abs(b.value - a.value);
  sum.drift = diff == 0 ? 0 : diff / std::hypot(a.error, b.error);  // 0: a constant quantity
  if (nb / 10 >= observers::kMinBlocks && sum.drift > kDriftLimit)
    sum.refuse("the estimate drifts: the run's first tenth differs from its second half by " +
               std::to_string(sum.drift).substr(0, 4) +
               " of their errors (not yet stationary, e.g. a transient too short)");
  return sum;
}

namespace {
// How long a replica averaged within its first `batches` batches (kAllBatches: all of it), in
// the records' time units: the one prefix every rare-event count below is cut at.
double averaged_until(const ReplicaRecord& r, int batches) {
  return batches == kAllBatches ? r.averaged_time : batches * r.batch_length;
}

// The durations (t0) of each replica's listed episodes that began before its `batches` batches
// end, cut there.
std::vector<double> episode_durations(const std::vector<ReplicaRecord>& records, double t0,
                                      int batches) {
  std::vector<double> d;
  for (const auto& r : records) {
    const double until = averaged_until(r, batches) / t0;
    for (const auto& e : r.gas.episodes)
      if (e.start < until)
        d.push_back((std::isnan(e.duration) ? until : std::min(until, e.start + e.duration)) -
                    e.start);
  }
  return d;
}
}  // namespace

double episode_coverage(const std::vector<ReplicaRecord>& records, double t0, int batches) {
  double covered = 0, total = 0;
  for (const auto& r : records) total += averaged_until(r, batches) / t0;
  for (double d : episode_durations(records, t0, batches)) covered += d;
  return total > 0 ? covered / total : 0;
}

double effective_episodes(const std::vector<ReplicaRecord>& records, double t0, int batches) {
  double sum = 0, sum2 = 0;
  for (double d : episode_durations(records, t0, batches)) {
    sum += d;
    sum2 += d * d;
  }
  return sum2 > 0 ? sum * sum / sum2 : 0;
}

DeepExpansions deep_expansions(const std::vector<ReplicaRecord>& records, double t0, int batches) {
  using X = observers::ExpansionRecorder;
  DeepExpansions d;
  double total = 0, deep_time = 0;
  for (const auto& r : records) {
    const double until = averaged_until(r, batches);
    d.averaged_time += until;
    d.deepest = std::max(d.deepest, r.expansions.deepest_before(until));
    // An episode that began before `until` counts whole: its number of expansions and those
    // into the window are those of all of it.
    for (const auto& e : r.expansions.deep_episodes) {
      if (e.start >= until) continue;
      ++d.deep_episodes;
      d.deep += e.expansions;
      d.into_window += e.into_window;
    }
    for (const auto& e : r.gas.episodes) d.gas_episodes += e.start * t0 < until;
    if (batches == kAllBatches) d.gas_episodes += static_cast<int>(r.gas.episodes_dropped);
    for (std::size_t k = 0; k < r.depth_time.size(); ++k) {
      total += r.depth_time[k];
      if (X::depth_bin_lo(static_cast<int>(k)) >= observers::kDeepDepth * (1 - 1e-12))
        deep_time += r.depth_time[k];
    }
  }
  d.time_fraction = total > 0 ? deep_time / total : 0;
  if (d.deepest >= observers::kReachDepth && d.deep_episodes < kDeep)
    d.needed_for_deep = kDeep * d.averaged_time / std::max(d.deep_episodes, 1);
  d.gas_coverage = episode_coverage(records, t0, batches);
  d.gas_effective = effective_episodes(records, t0, batches);
  if (d.gas_episodes >= 1 && d.gas_effective < kDeep && d.gas_coverage < kRareCoverage)
    d.needed_for_gas = kDeep * d.averaged_time / std::max(d.gas_effective, 1.0);
  d.needed_time = std::max(d.needed_for_deep, d.needed_for_gas);
  return d;
}

void require_deep_expansions(Summary& s, const DeepExpansions& d, const KnownGasRate* known,
                             double t0) {
  s.averaged_time = d.averaged_time;
  s.needed_time = d.needed_time;
  const double known_needed = known ? known->needed_t0() * t0 : 0;
  const bool short_of_known = known && known->coverage < kRareCoverage &&
                              d.gas_coverage < kRareCoverage && d.gas_episodes < kDeep &&
                              d.averaged_time < known_needed;
  if (short_of_known) s.needed_time = std::max(s.needed_time, known_needed);
  const double r = std::abs(s.error / s.value);
  s.time_for_1pct = std::max(s.needed_time, d.averaged_time * (r / 0.01) * (r / 0.01));
  if (d.needed_for_deep > d.averaged_time)
    s.refuse("expansions reached depth " + std::to_string(d.deepest).substr(0, 4) +
             " of the free length but only " + std::to_string(d.deep_episodes) +
             " independent episodes (of " + std::to_string(d.deep) +
             " expansions) passed 0.5: the rate of the deep ones, which this error depends on, is "
             "not established (" +
             std::to_string(kDeep) + " needed)");
  if (d.needed_for_gas > d.averaged_time)
    s.refuse("the gas held more than the commuter in " + std::to_string(d.gas_episodes) +
             " independent episodes, worth " +
             std::to_string(std::max(1L, std::lround(d.gas_effective))) +
             " by their durations: the rate of these multi-commuter states, which this error "
             "depends on, is not established (" +
             std::to_string(kDeep) + " needed)");
  const auto t0s = [](double t) {  // three significant digits, as in a sentence
    char b[32];
    std::snprintf(b, sizeof b, "%.3g t0", t);
    return std::string(b);
  };
  if (short_of_known)
    s.refuse("the run is too short to have met the multi-commuter states often enough: " +
             known->source + " saw " + std::to_string(static_cast<long long>(known->episodes)) +
             " in " + t0s(known->time_t0) + " of averaging, so " + std::to_string(kDeep) +
             " take about " + t0s(known->needed_t0()) + ", and this run averaged " +
             t0s(d.averaged_time / t0) + " and saw " + std::to_string(d.gas_episodes));
}

}  // namespace knudsen::runs
