#include "runs/first_passage.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "observers/gas_count.h"
#include "runs/ensemble.h"

namespace knudsen::runs {

std::vector<SurvivalStep> kaplan_meier(const std::vector<Passage>& passages) {
  std::vector<Passage> p = passages;
  // At equal times the events come first: a replica censored at t was at risk at t.
  std::sort(p.begin(), p.end(), [](const Passage& a, const Passage& b) {
    return a.time < b.time || (a.time == b.time && a.seen && !b.seen);
  });
  std::vector<SurvivalStep> steps;
  double S = 1, greenwood = 0;
  int at_risk = static_cast<int>(p.size());
  for (std::size_t i = 0; i < p.size();) {
    std::size_t j = i;
    int events = 0;
    while (j < p.size() && p[j].time == p[i].time) events += p[j++].seen;
    if (events > 0) {
      S *= 1 - static_cast<double>(events) / at_risk;
      const int left = at_risk - events;
      greenwood = left > 0 ? greenwood + static_cast<double>(events) / (at_risk * left) : greenwood;
      steps.push_back({p[i].time, at_risk, events, S, left > 0 ? S * std::sqrt(greenwood) : 0.0});
    }
    at_risk -= static_cast<int>(j - i);
    i = j;
  }
  return steps;
}

MedianPassage median_passage(const std::vector<Passage>& passages, double z) {
  MedianPassage m;
  m.replicas = static_cast<int>(passages.size());
  for (const auto& p : passages) {
    m.seen += p.seen;
    m.lower_bound = std::max(m.lower_bound, p.time);
  }
  const auto steps = kaplan_meier(passages);
  const auto half =
      std::find_if(steps.begin(), steps.end(), [](const SurvivalStep& s) { return s.S <= 0.5; });
  if (half == steps.end()) return m;
  m.known = true;
  m.median = half->t;
  m.lower_bound = 0;
  // S is 1 (with no error) before the first step, so the interval starts at a step, and it ends
  // at the step after the last one that holds: S is constant in between.
  bool any = false;
  m.upper = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < steps.size(); ++i) {
    if (std::abs(steps[i].S - 0.5) > z * steps[i].se) continue;
    if (!any) m.lower = steps[i].t;
    any = true;
    m.upper = i + 1 < steps.size() ? steps[i + 1].t : std::numeric_limits<double>::infinity();
  }
  if (!any) m.lower = m.upper = m.median;  // S jumps across 1/2 with no error: all passed at once
  return m;
}

AfterClustering after_clustering(const std::vector<ReplicaRecord>& records, const engine::System& s,
                                 double bin) {
  AfterClustering a;
  std::vector<ReplicaRecord> kept;
  BatchMasks masks;
  double lo = 0, hi = 0, after_all = 0;
  const double t0 = s.t0();
  for (const auto& r : records) {
    if (!r.state_recorded || !r.state.clustered || !(r.batch_length > 0)) continue;
    const int B = static_cast<int>(r.series.window_time.size());
    const double tc = r.state.clustering;
    const int first = static_cast<int>(std::ceil(tc * t0 / r.batch_length - 1e-9));
    if (first >= B || r.gas.time_at_k.empty()) continue;
    kept.push_back(r);
    masks.emplace_back(static_cast<std::size_t>(B), 0);
    std::fill(masks.back().begin() + first, masks.back().end(), 1);
    const double after = r.gas.time - tc;
    const double high = r.gas.time - r.gas.time_at_k[observers::GasCount::bin(1)];
    lo += std::max(0.0, high - tc);
    hi += std::min(high, after);
    after_all += after;
    a.time_t0 += (B - first) * r.batch_length / t0;
  }
  a.replicas = static_cast<int>(kept.size());
  if (kept.empty()) return a;
  a.dilute_n = summarise(replica_values(kept, s, bin, "dilute_n", masks));
  a.plateau_T = summarise(replica_values(kept, s, bin, "plateau_T", masks));
  a.spread_S = summarise(replica_values(kept, s, bin, "spread_S", masks));
  a.high_lo = lo / after_all;
  a.high_hi = hi / after_all;
  return a;
}

}  // namespace knudsen::runs
