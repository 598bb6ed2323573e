#pragma once
// The rods in the gas (observers/gas_count.h) over all replicas of a run: the time at each k
// summed over replicas, and every listed episode with its replica. This is what meta.gas holds
// and what error estimates that count independent episodes start from. Times in t0.
#include <cstdint>
#include <string>
#include <vector>

#include "runs/ensemble.h"
#include "runs/expansion_statistics.h"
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
  // Per recording replica: the fraction of its averaged time with k >= 2, and each listed
  // episode's time at k >= 2 (its own time_at_k summed: less than its duration when it merged
  // several stays), in the order of `episodes`.
  std::vector<double> high_fraction_per_replica;
  std::vector<double> episode_high_time;
};

GasStatistics gas_statistics(const std::vector<ReplicaRecord>& records);

// The fraction of the averaged time with more than the commuter in the gas (k >= 2), all
// replicas' time together, and its error from the replicas' scatter: the standard deviation of
// the per-replica fractions over sqrt(replicas) (NaN for fewer than two replicas).
struct HighFraction {
  double value = 0, error = 0;
};
HighFraction high_fraction(const GasStatistics& s);

// The distributions of the listed episodes, in t0, one definition of each:
//   duration   survival function of the closed episodes' durations (open ones left out);
//   gap        survival function of the time from one episode's end to the next one's start in
//              the same replica (after an open episode there is none; the time before a
//              replica's first episode and after its last is censored and left out). Every gap
//              exceeds kMerge by the episodes' definition;
//   k_max      the number of episodes (open ones included) whose largest k is k = 2, 3, ...;
//   mean_duration, cv (standard deviation over mean, population) of the closed durations;
//   residual_at_merge  the mean remaining duration of the closed episodes that lasted at least
//              kMerge, E[D - kMerge | D >= kMerge] (NaN when none did). For memoryless
//              (exponential) lifetimes it equals mean_duration and cv is 1; a larger residual
//              life means that an episode that has lasted long is likely to last longer;
//   carriers   the fewest episodes whose time at k >= 2 makes up half of the run's (the
//              longest first): how many events the time fraction rests on (0 without any).
struct GasEpisodeDistributions {
  Survival duration, gap;
  std::vector<int> k_max_value, k_max_count;  // k = 2 .. the largest seen, counts of episodes
  int closed = 0, gaps = 0;
  double mean_duration = 0, cv = 0, residual_at_merge = 0, mean_gap = 0;
  int carriers = 0;
};
GasEpisodeDistributions gas_episode_distributions(const GasStatistics& s);

// What the episodes do to the window and to S, batch by batch (runs/summaries.h): the batches
// of a replica that overlap one of its listed episodes are marked; `time` is the share of the
// averaged time they hold, and density, temperature and spread are each the mean over the
// marked batches divided by the mean over the others (the window's occupation per time, its
// mean squared velocity per occupation, S per time). Coarse by a batch at each end of every
// episode, so a batch longer than the episodes dilutes the ratios towards 1. NaN where either
// side is empty. `t0` converts the records' batch lengths to t0.
struct GasEffect {
  double time = 0, density = 0, temperature = 0, spread = 0;
};
GasEffect gas_effect(const std::vector<ReplicaRecord>& records, double t0);

// The batches of a replica that overlap one of its listed episodes (what gas_effect marks).
std::vector<char> episode_batches(const ReplicaRecord& r, double t0);

// The one-commuter state by itself: the dilute window's density and temperature
// (summaries dilute_n, plateau_T) over the batches that no listed multi-commuter episode
// overlaps, each replica a value (its blocking error over those batches); combined by
// summarise, with the concentration test. Coarse by a batch at each end of every episode, which
// errs on the side of leaving one-commuter time out. `time`: the share of the batches kept.
struct OneCommuter {
  Summary n, T;
  std::vector<double> n_replicas, T_replicas;  // each replica's own value, in order
  double time = 0;
};
OneCommuter one_commuter(const std::vector<ReplicaRecord>& records, const engine::System& s,
                         double bin);

}  // namespace knudsen::runs
