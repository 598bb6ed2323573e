#pragma once
// The state of the rods, read from the configuration, and the times at which it changes for good.
//
// The paper's steady state is one rod commuting between the hot wall and N - 1 rods packed at
// the right wall. Its start is a homogeneous gas. The gas count (observers/gas_count.h) counts
// the rods left of the last wide gap, but a dense gas has no wide gap, so k = 1 alone does not
// say that the other rods are packed. Here the configuration also says how far the rods right
// of the gas lie from their packed places.
//
// Definitions (the same for any N, L, d and T0; times in t0, lengths as fractions of
// x1 = L - (N - 1) d):
//   gas rods     rods 0..k-1 with k the gas count's k (its hold included);
//   the rest     rods k..N-1; their deficit delta is the mean distance of their centres from
//                their packed places against the right wall, the mean over i >= k of the free
//                length right of rod i: delta = sum_{j > k} gap(j) (j - k) / (N - k);
//   packed       delta <= kSlack x1. A cluster spread evenly over a layer kThreshold x1 deeper
//                than its packed boundary (the depth at which the expansions' recorder starts an
//                expansion, observers/expansions.h) has delta = kThreshold x1 / 2 = kSlack x1;
//                the release's packed-start cluster at N = 187, e = 0.9999 has a mean delta of
//                907 - 902.4 = 4.6 d, 0.0057 x1, a ninth of the slack, and a homogeneous gas has
//                delta of the order of x1 / 2.
//   state        one commuter: packed and k = 1; gas beside a cluster: packed and k >= 2 with
//                rods left in the cluster (hot rods or clumps at rest in the gas); otherwise a
//                fluid: dilute when more than half of the rods are gas rods (k > N / 2, all of
//                them when no rod is left in a cluster), dense otherwise.
//   window       the time in windows of kWindow t0 from the start; a window is one commuter when
//                the rods were so at least half of its samples (the map's rule, k = 1 at least
//                half the time, read from the whole configuration), other otherwise. A second
//                rod lingers at the cluster for 1e2-1e3 t0 (observers/gas_count.h) and the
//                commuter re-compacts an expansion within a few round trips, so within a window
//                these are visits and do not decide it.
//   for good     a state counts as reached when kPersist / kWindow windows in a row are of its
//                kind (one commuter, or other): kPersist = GasCount::kMerge t0 is the cluster's
//                own relaxation time (the gas count joins returns to k = 1 shorter than that into
//                one episode for the same reason), so a run of windows that long is a state, a
//                shorter one a visit. The time of a change is the start of its first window.
//   tau_c        clustering time: the start of the first run of one-commuter windows;
//   tau_m        escape time: the start of the first run of other windows after tau_c.
// Sampled with the gas count (every GasCount::kSample t0), each sample standing for the interval
// before it; reading only the gaps, it flushes no flight and leaves the profiles' bits alone.
#include <array>
#include <cstdint>
#include <vector>

#include "common/state_io.h"
#include "observers/gas_count.h"

namespace knudsen::observers {

enum class RodState : int {
  kOneCommuter = 0,
  kGasBesideCluster = 1,
  kDenseFluid = 2,
  kDiluteFluid = 3
};
constexpr int kRodStates = 4;
const char* rod_state_name(RodState s);  // one_commuter, gas_beside_cluster, dense_fluid, ...

// A change of the state for good: from `start` (t0) on, one commuter or not.
struct StatePassage {
  double start = 0;
  bool one_commuter = false;
};

struct StateRecord {
  double time = 0;                           // t0 observed
  std::array<double, kRodStates> time_in{};  // t0 in each state
  std::vector<StatePassage> passages;        // the first kMaxPassages changes for good, in order
  std::uint64_t passages_dropped = 0;
  // Clustering: tau_c, or (when none was confirmed) the time it is known to exceed.
  bool clustered = false;
  double clustering = 0;
  // Escape after clustering: tau_m, or the time it is known to exceed (only when clustered).
  bool escaped = false;
  double escape = 0;
  RodState last = RodState::kOneCommuter;  // the state at the last sample
  double last_delta = 0;                   // delta / x1 at the last sample
};

class ClusterState {
 public:
  static constexpr double kSlack = ExpansionRecorder::kThreshold / 2;
  static constexpr double kWindow = 1e3;
  static constexpr double kPersist = GasCount::kMerge;
  static constexpr int kWindowSamples = static_cast<int>(kWindow / GasCount::kSample);
  static constexpr int kPersistWindows = static_cast<int>(kPersist / kWindow);
  static constexpr int kMaxPassages = 256;

  ClusterState() = default;
  // N < 2 records nothing.
  ClusterState(int N, double L, double d);

  bool enabled() const { return enabled_; }

  // The state of `chain` (gaps as in GasCount::sample) whose gas rods are 0..k-1, and delta / x1.
  template <class Chain>
  std::pair<RodState, double> classify(const Chain& chain, int k) const {
    const int N = chain.size();
    if (k >= N) return {RodState::kDiluteFluid, 1.0};
    double sum = 0;
    for (int j = k + 1; j <= N; ++j) sum += chain.gap(j) * (j - k);
    const double delta = sum / (N - k) / x1_;
    if (!(delta <= kSlack))
      return {2 * k > N ? RodState::kDiluteFluid : RodState::kDenseFluid, delta};
    return {k == 1 ? RodState::kOneCommuter : RodState::kGasBesideCluster, delta};
  }
  // One sample, after the gas count's sample of the same configuration.
  template <class Chain>
  void sample(const Chain& chain, int k) {
    const auto [s, delta] = classify(chain, k);
    last_delta_ = delta;
    add_sample(s);
  }
  void add_sample(RodState s);

  RodState state() const { return state_; }
  std::int64_t samples() const { return samples_; }
  // The record after `averaged` t0 of averaging (at or after the last sample).
  StateRecord record(double averaged) const;

  void save(StateWriter& out) const;
  void load(StateReader& in);

 private:
  bool enabled_ = false;
  double x1_ = 1;
  std::int64_t samples_ = 0;
  std::array<double, kRodStates> time_in_{};
  RodState state_ = RodState::kOneCommuter;
  double last_delta_ = 0;
  int window_one_ = 0;        // one-commuter samples in the current window
  std::int64_t windows_ = 0;  // windows completed
  bool stretch_one_ = false;  // whether the current run of windows is one commuter
  double stretch_start_ = 0;  // t0: the start of its first window
  int stretch_windows_ = 0;
  std::vector<StatePassage> passages_;
  std::uint64_t dropped_ = 0;
  bool clustered_ = false, escaped_ = false;
  double clustering_ = 0, escape_ = 0;
};

}  // namespace knudsen::observers
