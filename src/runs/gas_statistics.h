#pragma once
// The rods in the gas (observers/gas_count.h) over all replicas of a run: the time at each k
// summed over replicas, and every listed episode with its replica. This is what meta.gas holds
// and what error estimates that count independent episodes start from. Times in t0.
#include <cstdint>
#include <string>
#include <vector>

#include "runs/ensemble.h"
#include "runs/summaries.h"

namespace knudsen::runs {

struct GasEpisodeRow {
  int replica = 0;
  double start = 0, duration = 0;  // duration NaN: still open at the end of its replica
  int k_max = 0;
};

struct GasStatistics {
  int replicas = 0;  // replicas that recorded the gas (results of older builds did not)
  double time = 0;   // averaged time summed over those replicas
  std::vector<double> time_at_k, fraction;          // k = 1..kMaxK, the last entry k > kMaxK
  std::vector<GasEpisodeRow> episodes;              // in replica order, then in time
  std::uint64_t episodes_dropped = 0;               // beyond the listed ones, not in `episodes`
  std::vector<std::uint64_t> episodes_per_replica;  // listed and dropped, per recording replica
  std::vector<int> replica_index;                   // the index of each recording replica
  int open = 0;                                     // episodes still open at their replica's end
  double longest = 0;                               // the longest closed episode (0: none)
};

GasStatistics gas_statistics(const std::vector<ReplicaRecord>& records);

// The multi-commuter rate of the md result at `path`, a longer run of the system `sys` (the same
// N, e and L/d; UsageError naming the flag otherwise, or when it recorded no gas count).
KnownGasRate known_gas_rate(const std::string& path, const engine::System& sys);

}  // namespace knudsen::runs
