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
    const auto& marks = r.expansions.batch_depth;
    const std::size_t B = ser.window_time.size();
    const double tb = r.batch_length;
    c.expansions += static_cast<int>(r.expansions.deeper_than(depth));
    for (std::size_t b = 0; b < B; ++b) {
      time += tb;
      n += ser.window_time[b];
      S += ser.spread[b];
      if (!(b < marks.size() && marks[b] >= depth)) continue;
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
    const auto& g = r.expansions;
    st.averaged_time += r.averaged_time;
    st.count += static_cast<int>(g.count);
    st.open += g.open;
    st.listed += static_cast<int>(g.listed.size());
    for (std::size_t i = 0; i < g.listed.size(); ++i) {
      depth.push_back(g.listed[i].depth);
      if (std::isfinite(g.listed[i].duration)) duration.push_back(g.listed[i].duration);
      if (std::isfinite(g.listed_waiting[i])) waiting.push_back(g.listed_waiting[i]);
    }
  }
  st.mean_waiting =
      st.count > 0 ? st.averaged_time / st.count : std::numeric_limits<double>::quiet_NaN();
  st.depth = survival(depth);
  st.duration = survival(duration);
  st.waiting = survival(waiting);
  return st;
}

}  // namespace knudsen::runs
