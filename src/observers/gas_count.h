#pragma once
// How many rods are in the gas between the hot wall and the cluster: the paper's picture has one,
// the commuter, but a rod flung off the cluster can stay in the gas for 1e5-1e6 t0.
//
// Definition (the same for any N, L, d and T0; times in t0 = L sqrt(m / T0)):
//   separated    rod i >= 1 at time t when the free gap between it and rod i + 1 (for rod N - 1:
//                the right wall) exceeds g = kGapFraction x1, x1 = L - (N - 1) d. kGapFraction is
//                the expansions' threshold (observers/expansions.h): a gap that wide is beyond the
//                cluster edge's ordinary breathing.
//   k(t)         the number of gas rods: rods 0..k-1 are in the gas, where k - 1 is the largest
//                index i >= 1 separated at some sample within the last kHold t0 (this sample
//                included), or k = 1 (the commuter alone) if none was.
//   episode      a stretch with k >= 2, as one independent event: it starts at the sample
//                where k first reaches 2 and ends where k fell back to 1 for good, i.e. for
//                longer than kMerge; its duration runs to the end of its last interval at k >= 2.
//                A second rod lingers within g of the cluster for 1e2-1e3 t0 and a burst sheds
//                its rods one by one, so returns to k = 1 shorter than the cluster's own
//                relaxation (kMerge) belong to the same event.
// Samples are taken every kSample t0 from the start of averaging; sample j (j = 1, 2, ...) stands
// for the interval ((j - 1) kSample, j kSample], and the time since the last sample counts with
// the last sample's k. An episode starts at the beginning of its first interval and ends at the
// end of its last. The hold makes k a level that each gas rod keeps for kHold after it was last
// seen separated, so the time at k >= 2 is over-counted by at most kHold per step down; that is
// small beside the 1e5 t0 episodes this is for, and it keeps one stay from counting as many.
#include <cstdint>
#include <vector>

#include "common/state_io.h"
#include "observers/expansions.h"

namespace knudsen::observers {

struct GasEpisode {
  double start = 0;     // t0 since the start of averaging
  double duration = 0;  // t0 (NaN: still open at the end)
  int k_max = 0;        // the largest k during it
  // t0 at k = 2, 3, ..., min(k_max, kMaxK + 1) within it (the last entry, past kMaxK: overflow).
  std::vector<double> time_at_k;
};

// What a replica's gas count holds at a given moment, the open tail included.
struct GasRecord {
  double time = 0;                     // t0 observed (the averaged time)
  std::vector<double> time_at_k;       // t0 at k = 1..kMaxK; the last entry: k > kMaxK
  std::vector<GasEpisode> episodes;    // the first kMaxEpisodes, in order
  std::uint64_t episodes_dropped = 0;  // later ones, counted only
};

class GasCount {
 public:
  static constexpr double kGapFraction = ExpansionRecorder::kThreshold;
  // The sample interval: a rod crossing the gas takes about a t0 (a commuter round trip is about
  // 2 t0), so a sample every half t0 sees a gas rod several times per crossing. A sample costs a
  // scan of the N gaps, less than the engine's epoch shift every 2.048 t0 (observers/recorder.h:
  // no flush). A power of two, so that sample times are exact in t0.
  static constexpr double kSample = 0.5;
  // The hold: a gas rod that reaches the cluster bounces off it, or is hit by the commuter, and
  // is far again within a round trip or two; several round trips (20 samples) keep such a
  // touch from ending its stay. A rod that stays within g of the cluster for longer has joined it.
  static constexpr double kHold = 10;
  // Returns to k = 1 shorter than this join one episode: the relaxation time of the cluster's
  // shape from the packed start, measured at N = 187 (runs/relaxation.h: 1e3-6e3 t0), is the
  // time over which its state, and so the chance of another burst, stays correlated.
  static constexpr double kMerge = 1e4;
  static constexpr int kMaxK = 16;          // k > kMaxK shares the overflow bin
  static constexpr int kMaxEpisodes = 256;  // listed per replica; later ones are only counted
  static constexpr int kHoldSamples = static_cast<int>(kHold / kSample);

  // The bin of k in GasRecord::time_at_k.
  static int bin(int k) { return (k <= kMaxK ? k : kMaxK + 1) - 1; }

  GasCount() = default;
  // N < 2 records nothing (there is no cluster).
  GasCount(int N, double L, double d, double T0);

  bool enabled() const { return enabled_; }
  double interval() const { return interval_; }  // kSample in time units
  std::int64_t samples() const { return samples_; }
  int k() const { return k_; }

  // One sample of `chain` (anything with size() and gap(k), the free gap left of rod k in the
  // engine's reduced frame: gap(i + 1) lies between rods i and i + 1, gap(N) at the right wall).
  // The gaps add up to the free length L - N d, so the scan from the hot wall ends once what is
  // left of it cannot hold a gap beyond g: after two or three gaps in the one-commuter state,
  // whose cluster holds a few percent of x1 (the margin covers the round-off of the sum).
  template <class Chain>
  void sample(const Chain& chain) {
    int separated = 0;
    double left = free_length_ - chain.gap(0) - chain.gap(1);
    for (int i = 1; i < chain.size() && left > gap_ - margin_; ++i) {
      const double g = chain.gap(i + 1);
      if (g > gap_) separated = i;
      left -= g;
    }
    add_sample(separated);
  }
  // One sample whose largest separated rod is `separated` (0: none).
  void add_sample(int separated);

  // The statistics after `averaged` time units of averaging (at or after the last sample).
  GasRecord record(double averaged) const;

  void save(StateWriter& out) const;
  void load(StateReader& in);

 private:
  int held_k() const;  // 1 + the largest separated index of the held samples

  bool enabled_ = false;
  int rods_ = 0;
  double gap_ = 0, free_length_ = 0, margin_ = 0, interval_ = 0, inv_t0_ = 0;
  std::int64_t samples_ = 0;
  std::vector<std::int64_t> recent_;  // the separated index of the last kHoldSamples samples
  int k_ = 1;
  std::vector<double> time_at_k_;
  std::vector<GasEpisode> episodes_;
  std::uint64_t dropped_ = 0;
  bool open_ = false;
  double last_high_end_ = 0;  // t0: the end of the last interval with k >= 2
  GasEpisode current_;
};

}  // namespace knudsen::observers
