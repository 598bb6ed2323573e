#include "runs/expansion_digest.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace knudsen::runs {

std::uint64_t ExpansionDigest::deeper_than(double depth) const {
  for (int k = 0; k < kDepthMarkCount; ++k)
    if (depth == kDepthMarks[k]) return deeper.at(k);
  throw std::logic_error("ExpansionDigest::deeper_than: " + std::to_string(depth) +
                         " is not one of the depth marks");
}

double ExpansionDigest::deepest_before(double until) const {
  double d = 0;
  for (std::size_t i = 0; i < record_start.size() && record_start[i] < until; ++i)
    d = std::max(d, record_depth[i]);
  return d;
}

ExpansionDigest digest_expansions(const std::vector<observers::Expansion>& xs, double merge,
                                  double batch_length, int batches, double averaged_time) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  ExpansionDigest g;
  g.count = xs.size();
  while (g.count > g.stride * kListed) g.stride *= 2;
  g.batch_depth.assign(std::max(batches, 0), 0.0);
  double deepest = 0, last_end = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < xs.size(); ++i) {
    const auto& x = xs[i];
    const bool open = std::isnan(x.duration);
    g.open += open;
    const double end = open ? averaged_time : x.start + x.duration;
    for (int k = 0; k < kDepthMarkCount; ++k) g.deeper[k] += x.depth >= kDepthMarks[k];
    if (i % g.stride == 0) {
      g.listed.push_back(x);
      g.listed_waiting.push_back(i > 0 ? x.start - xs[i - 1].start : nan);
    }
    if (x.depth > deepest) {
      deepest = x.depth;
      g.record_start.push_back(x.start);
      g.record_depth.push_back(x.depth);
    }
    if (x.depth >= kDeepDepth) {
      if (g.deep_episodes.empty() || x.start > last_end + merge) g.deep_episodes.push_back({});
      auto& e = g.deep_episodes.back();
      if (e.expansions == 0) e.start = x.start;
      ++e.expansions;
      e.into_window += x.depth >= kWindowDepth;
      e.deepest = std::max(e.deepest, x.depth);
      last_end = std::max(last_end, end);
      e.end = last_end;
    }
    const int first = batch_length > 0 ? static_cast<int>(std::floor(x.start / batch_length)) : 0;
    if (batch_length > 0 && first >= 0 && first < batches) {
      const int last =
          std::clamp(static_cast<int>(std::ceil(end / batch_length)), first + 1, batches);
      for (int b = first; b < last; ++b) g.batch_depth[b] = std::max(g.batch_depth[b], x.depth);
    }
  }
  return g;
}

}  // namespace knudsen::runs
