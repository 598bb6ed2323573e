#include "runs/gas_statistics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/error.h"
#include "runs/md_result.h"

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
    for (const auto& e : r.gas.episodes) {
      s.episodes.push_back({r.index, e.start, e.duration, e.k_max});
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

KnownGasRate known_gas_rate(const std::string& path, const engine::System& sys) {
  const MdResult ref = [&] {
    try {
      return read_md_result(path, MdContent::Records);
    } catch (const UsageError& e) {
      throw UsageError(std::string("flag --rare-reference: ") + e.what());
    }
  }();
  const auto same = [](double a, double b) { return std::abs(a - b) <= 1e-12 * std::abs(b); };
  const auto describe = [](const engine::System& s) {
    char b[96];
    std::snprintf(b, sizeof b, "N = %d, e = %.10g, L/d = %.10g", s.N, s.e, s.L / s.d);
    return std::string(b);
  };
  if (ref.sys.N != sys.N || !same(ref.sys.e, sys.e) || !same(ref.sys.L * sys.d, sys.L * ref.sys.d))
    throw UsageError("flag --rare-reference: " + path + " is a run of " + describe(ref.sys) +
                     ", not of this run's " + describe(sys));
  const GasStatistics g = gas_statistics(ref.records);
  if (g.replicas == 0)
    throw UsageError("flag --rare-reference: " + path +
                     " recorded no gas count (a result of an "
                     "older build)");
  KnownGasRate k;
  k.source = path;
  k.episodes = static_cast<double>(g.episodes.size() + g.episodes_dropped);
  k.time_t0 = g.time;
  k.coverage = episode_coverage(ref.records, ref.sys.t0(), kAllBatches);
  return k;
}

}  // namespace knudsen::runs
