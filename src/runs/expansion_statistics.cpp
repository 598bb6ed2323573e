#include "runs/expansion_statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace knudsen::runs {

Survival survival(std::vector<double> sample) {
  std::sort(sample.begin(), sample.end());
  Survival s;
  const double n = static_cast<double>(sample.size());
  for (std::size_t i = 0; i < sample.size(); ++i) {
    s.x.push_back(sample[i]);
    s.p.push_back((n - static_cast<double>(i)) / n);
  }
  return s;
}

CarriedShare carried_share(const std::vector<ReplicaRecord>& records, double depth) {
  CarriedShare c;
  c.depth = depth;
  double time = 0, time_in = 0, n = 0, n_in = 0, S = 0, S_in = 0;
  for (const auto& r : records) {
    const auto& ser = r.series;
    const int B = static_cast<int>(ser.window_time.size());
    const double tb = r.batch_length;
    std::vector<char> marked(B, 0);
    for (const auto& x : r.expansions) {
      if (!(x.depth > depth)) continue;
      ++c.expansions;
      const double end = std::isfinite(x.duration) ? x.start + x.duration : B * tb;
      const int first = std::clamp(static_cast<int>(std::floor(x.start / tb)), 0, B);
      const int last = std::clamp(static_cast<int>(std::ceil(end / tb)), first + 1, B);
      for (int b = first; b < last; ++b) marked[b] = 1;
    }
    for (int b = 0; b < B; ++b) {
      time += tb;
      n += ser.window_time[b];
      S += ser.spread[b];
      if (!marked[b]) continue;
      time_in += tb;
      n_in += ser.window_time[b];
      S_in += ser.spread[b];
    }
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  c.time = time > 0 ? time_in / time : nan;
  c.density = n > 0 ? n_in / n : nan;
  c.spread = S != 0 ? S_in / S : nan;
  return c;
}

ExpansionStatistics expansion_statistics(const std::vector<ReplicaRecord>& records) {
  ExpansionStatistics st;
  std::vector<double> depth, duration, waiting;
  for (const auto& r : records) {
    st.averaged_time += r.averaged_time;
    for (std::size_t i = 0; i < r.expansions.size(); ++i) {
      const auto& x = r.expansions[i];
      depth.push_back(x.depth);
      if (std::isfinite(x.duration))
        duration.push_back(x.duration);
      else
        ++st.open;
      if (i > 0) waiting.push_back(x.start - r.expansions[i - 1].start);
    }
  }
  st.count = static_cast<int>(depth.size());
  st.mean_waiting =
      st.count > 0 ? st.averaged_time / st.count : std::numeric_limits<double>::quiet_NaN();
  st.depth = survival(depth);
  st.duration = survival(duration);
  st.waiting = survival(waiting);
  return st;
}

}  // namespace knudsen::runs
