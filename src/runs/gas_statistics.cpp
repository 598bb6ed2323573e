#include "runs/gas_statistics.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <tuple>

#include "runs/standard_error.h"

namespace knudsen::runs {

GasStatistics gas_statistics(const std::vector<ReplicaRecord>& records) {
  using G = observers::GasCount;
  GasStatistics s;
  s.time_at_k.assign(G::kMaxK + 1, 0.0);
  for (const auto& r : records) {
    if (r.gas.time_at_k.size() != s.time_at_k.size()) continue;
    ++s.replicas;
    s.replica_index.push_back(r.index);
    s.time += r.gas.time;
    for (std::size_t k = 0; k < s.time_at_k.size(); ++k) s.time_at_k[k] += r.gas.time_at_k[k];
    s.high_fraction_per_replica.push_back(
        r.gas.time > 0 ? 1 - r.gas.time_at_k[G::bin(1)] / r.gas.time : NAN);
    for (const auto& e : r.gas.episodes) {
      s.episodes.push_back({r.index, e.start, e.duration, e.k_max});
      s.episode_high_time.push_back(std::accumulate(e.time_at_k.begin(), e.time_at_k.end(), 0.0));
      if (std::isnan(e.duration))
        ++s.open;
      else
        s.longest = std::max(s.longest, e.duration);
    }
    s.episodes_dropped += r.gas.episodes_dropped;
    s.episodes_per_replica.push_back(r.gas.episodes.size() + r.gas.episodes_dropped);
  }
  for (double t : s.time_at_k) s.fraction.push_back(s.time > 0 ? t / s.time : NAN);
  return s;
}

HighFraction high_fraction(const GasStatistics& s) {
  HighFraction h;
  h.value = s.time > 0 ? 1 - s.time_at_k[observers::GasCount::bin(1)] / s.time : NAN;
  h.error = standard_error(s.high_fraction_per_replica);
  return h;
}

GasEpisodeDistributions gas_episode_distributions(const GasStatistics& s) {
  using G = observers::GasCount;
  GasEpisodeDistributions d;
  std::vector<double> durations, gaps;
  for (std::size_t i = 0; i < s.episodes.size(); ++i) {
    const auto& e = s.episodes[i];
    if (!std::isnan(e.duration)) durations.push_back(e.duration);
    if (i > 0 && s.episodes[i - 1].replica == e.replica && !std::isnan(s.episodes[i - 1].duration))
      gaps.push_back(e.start - (s.episodes[i - 1].start + s.episodes[i - 1].duration));
    if (e.k_max >= 2) {
      const auto k = static_cast<std::size_t>(e.k_max - 2);
      if (d.k_max_count.size() <= k) d.k_max_count.resize(k + 1, 0);
      ++d.k_max_count[k];
    }
  }
  for (std::size_t k = 0; k < d.k_max_count.size(); ++k)
    d.k_max_value.push_back(static_cast<int>(k) + 2);
  d.closed = static_cast<int>(durations.size());
  d.gaps = static_cast<int>(gaps.size());
  const auto mean = [](const std::vector<double>& v) {
    return v.empty() ? NAN
                     : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  };
  d.mean_duration = mean(durations);
  d.mean_gap = mean(gaps);
  double ss = 0;
  std::vector<double> residual;
  for (double x : durations) {
    ss += (x - d.mean_duration) * (x - d.mean_duration);
    if (x >= G::kMerge) residual.push_back(x - G::kMerge);
  }
  d.cv = durations.empty()
             ? NAN
             : std::sqrt(ss / static_cast<double>(durations.size())) / d.mean_duration;
  d.residual_at_merge = mean(residual);
  std::vector<double> held = s.episode_high_time;
  std::sort(held.begin(), held.end(), std::greater<>());
  const double total = std::accumulate(held.begin(), held.end(), 0.0);
  double sum = 0;
  for (std::size_t i = 0; i < held.size() && total > 0; ++i) {
    sum += held[i];
    if (sum >= 0.5 * total) {
      d.carriers = static_cast<int>(i) + 1;
      break;
    }
  }
  d.duration = survival(durations);
  d.gap = survival(gaps);
  return d;
}

std::vector<char> episode_batches(const ReplicaRecord& r, double t0) {
  const double tb = r.batch_length / t0;
  std::vector<char> marked(r.series.window_time.size(), 0);
  for (const auto& e : r.gas.episodes) {
    const double end = std::isnan(e.duration) ? r.averaged_time / t0 : e.start + e.duration;
    for (std::size_t b = static_cast<std::size_t>(std::max(0.0, std::floor(e.start / tb)));
         b < marked.size() && static_cast<double>(b) * tb < end; ++b)
      marked[b] = 1;
  }
  return marked;
}

OneCommuter one_commuter(const std::vector<ReplicaRecord>& records, const engine::System& s,
                         double bin) {
  BatchMasks keep;
  for (const auto& r : records) {
    keep.push_back(episode_batches(r, s.t0()));
    for (auto& k : keep.back()) k = !k;
  }
  OneCommuter out;
  for (auto [name, sum, values] : {std::tuple{"dilute_n", &out.n, &out.n_replicas},
                                   std::tuple{"plateau_T", &out.T, &out.T_replicas}}) {
    const auto v = replica_values(records, s, bin, name, keep);
    *sum = summarise(v);
    require_no_concentration(*sum, v);
    for (const auto& x : v) values->push_back(x.value);
  }
  double kept = 0, all = 0;
  for (std::size_t i = 0; i < records.size(); ++i) {
    all += static_cast<double>(keep[i].size());
    for (char k : keep[i]) kept += k;
  }
  out.time = all > 0 ? kept / all : NAN;
  return out;
}

GasEffect gas_effect(const std::vector<ReplicaRecord>& records, double t0) {
  // [0]: batches outside every episode, [1]: batches overlapping one.
  double time[2] = {0, 0}, occ[2] = {0, 0}, vel2[2] = {0, 0}, S[2] = {0, 0};
  for (const auto& r : records) {
    const auto& ser = r.series;
    const double tb = r.batch_length / t0;
    const std::vector<char> marked = episode_batches(r, t0);
    for (std::size_t b = 0; b < marked.size(); ++b) {
      const int m = marked[b];
      time[m] += tb;
      occ[m] += ser.window_time[b];
      vel2[m] += ser.window_vel2[b];
      S[m] += ser.spread[b];
    }
  }
  const auto ratio = [](double a, double b) {
    return b != 0 && std::isfinite(a / b) ? a / b : NAN;
  };
  GasEffect g;
  g.time = ratio(time[1], time[0] + time[1]);
  g.density = ratio(ratio(occ[1], time[1]), ratio(occ[0], time[0]));
  g.temperature = ratio(ratio(vel2[1], occ[1]), ratio(vel2[0], occ[0]));
  g.spread = ratio(ratio(S[1], time[1]), ratio(S[0], time[0]));
  return g;
}

}  // namespace knudsen::runs
