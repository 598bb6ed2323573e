#pragma once
// A replica's expansions (observers/expansions.h) in bounded form, as its record keeps them.
//
// At the paper's length a replica records 10^5-10^6 expansions, bunched in the multi-commuter
// episodes, and the full list would make a result 100-200 MB. What the rare-event rules and the
// statistics use is kept whole, and the list is thinned:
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
// The digest of a digest's own listed sample is not the digest: it is made once, from the
// recorder's full list (or from the full list of a result written before digests).
#include <cstdint>
#include <vector>

#include "observers/expansions.h"

namespace knudsen::runs {

constexpr int kListed = 512;
// Depth marks (fractions of x1): the recorder's threshold, half way to deep, deep, the window.
constexpr double kReachDepth = 0.25, kDeepDepth = 0.5, kWindowDepth = 0.9;
inline constexpr double kDepthMarks[] = {observers::ExpansionRecorder::kThreshold, kReachDepth,
                                         kDeepDepth, kWindowDepth};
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
  std::vector<observers::Expansion> listed;
  std::vector<double> listed_waiting;
  std::vector<DeepEpisode> deep_episodes;
  std::vector<double> record_start, record_depth;
  std::vector<double> batch_depth;

  // The number at least as deep as `depth`, which must be one of kDepthMarks.
  std::uint64_t deeper_than(double depth) const;
  // The deepest expansion that began before `until` (0: none).
  double deepest_before(double until) const;
};

// `merge`, `batch_length` and `averaged_time` in the list's time units; `batches` the number of
// batches of the record's series.
ExpansionDigest digest_expansions(const std::vector<observers::Expansion>& xs, double merge,
                                  double batch_length, int batches, double averaged_time);

}  // namespace knudsen::runs
