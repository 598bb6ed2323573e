#pragma once
// A replica's expansions (observers/expansions.h) in bounded form, as its record keeps them.
//
// At the paper's length a replica records 10^5-10^6 expansions, bunched in the multi-commuter
// episodes, and while several rods are in the gas the cluster's edge rod is a gas rod whose every
// excursion is one: tens of millions. What the rare-event rules and the statistics use is kept
// whole, and the list is thinned:
//   count, open     every expansion, and whether the last is still open at the end;
//   deeper          the number of expansions at least as deep as each of kDepthMarks;
//   listed          every stride-th expansion (the first included), stride the smallest power
//                   of two that keeps at most kListed; a systematic sample in time, with each
//                   one's waiting time from the previous expansion's start (NaN for the first);
//   deep_episodes   the expansions deeper than kDeepDepth merged into independent episodes, a
//                   new one starting more than `merge` after the latest end so far (an open
//                   expansion ends at the end of averaging): their start, end, number, deepest
//                   depth and how many of them reached kWindowDepth;
//   records         each expansion that was deeper than every one before it: (start, depth), so
//                   the deepest expansion of any prefix of the run is known;
//   batch_depth     per batch of the record's series, the deepest expansion overlapping it
//                   (0: none), batches [floor(start / tb), ceil(end / tb)).
// The digest is built as the expansions come (ExpansionDigestBuilder), so that its memory is
// bounded whatever the run's length: the thinning halves the listed sample when it would exceed
// kListed, which leaves exactly every stride-th one, and batch_depth is kept in slots of a length
// that doubles when they would exceed kMaxSlots, which the record's batches (ExactProfile's,
// whose length doubles the same way from the same start) are whole multiples of. The digest of a
// digest's own listed sample is not the digest: it is made once, from every expansion.
#include <cstdint>
#include <vector>

#include "common/state_io.h"

namespace knudsen::observers {

struct Expansion {
  double start = 0;     // time since the start of averaging (time units)
  double duration = 0;  // until D fell below kThreshold / 2 (NaN: still open at the end)
  double depth = 0;     // largest D during it
  double area = 0;      // integral of D dt over it (time units)
  double trigger_speed = 0, trigger_time = 0;  // the launch before it (speed in sqrt(T0))
};

constexpr int kListed = 512;
// Depth marks (fractions of x1): the recorder's threshold, half way to deep, deep, the window.
constexpr double kExpansionThreshold = 0.1;
constexpr double kReachDepth = 0.25, kDeepDepth = 0.5, kWindowDepth = 0.9;
inline constexpr double kDepthMarks[] = {kExpansionThreshold, kReachDepth, kDeepDepth,
                                         kWindowDepth};
constexpr int kDepthMarkCount = 4;

struct DeepEpisode {
  double start = 0, end = 0;  // time units since averaging began
  int expansions = 0, into_window = 0;
  double deepest = 0;
};

struct ExpansionDigest {
  std::uint64_t count = 0, stride = 1;
  int open = 0;
  std::vector<std::uint64_t> deeper = std::vector<std::uint64_t>(kDepthMarkCount, 0);
  std::vector<Expansion> listed;
  std::vector<double> listed_waiting;
  std::vector<DeepEpisode> deep_episodes;
  std::vector<double> record_start, record_depth;
  std::vector<double> batch_depth;

  // The number at least as deep as `depth`, which must be one of kDepthMarks.
  std::uint64_t deeper_than(double depth) const;
  // The deepest expansion that began before `until` (0: none).
  double deepest_before(double until) const;
};

class ExpansionDigestBuilder {
 public:
  static constexpr int kMaxSlots = 4096;

  ExpansionDigestBuilder() = default;
  // `merge` (the deep episodes') and `slot` (the first length of the batch marks' slots) in the
  // expansions' time units; slot > 0.
  ExpansionDigestBuilder(double merge, double slot);

  // The next expansion in order of start; an open one (NaN duration) ends at `averaged_time`,
  // and only the last may be open.
  void add(const Expansion& x, double averaged_time);
  // The digest of what was added, with the batch marks of `batches` batches of `batch_length`,
  // which must be a power-of-two multiple of the slot.
  ExpansionDigest digest(double batch_length, int batches) const;

  void save(StateWriter& out) const;
  void load(StateReader& in);

 private:
  ExpansionDigest d_;  // all but batch_depth, which is in slots_
  double merge_ = 0, slot_ = 1;
  std::vector<double> slots_;
  double deepest_ = 0, last_end_ = 0, last_start_ = 0;
  bool any_deep_ = false;
};

// The digest of a whole list at once (as a run's record makes it, and of the full list an older
// result holds); `merge`, `batch_length` and `averaged_time` in the list's time units, `batches`
// the number of batches of the record's series.
ExpansionDigest digest_expansions(const std::vector<Expansion>& xs, double merge,
                                  double batch_length, int batches, double averaged_time);

}  // namespace knudsen::observers
