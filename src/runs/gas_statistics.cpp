#include "runs/gas_statistics.h"

#include <algorithm>
#include <cmath>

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

}  // namespace knudsen::runs
