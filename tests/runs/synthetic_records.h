#pragma once
// Synthetic replica records for the tests of the summaries, the convergence and the relaxation:
// `replicas` records of `batches` batches of length 1 whose window density, window temperature,
// S and mean centre all follow x_b = value(b), called replica after replica, batch after batch.
#include <vector>

#include "runs/ensemble.h"

namespace knudsen::test {

template <class Value>
std::vector<runs::ReplicaRecord> synthetic_records(int replicas, int batches, Value value) {
  std::vector<runs::ReplicaRecord> records(static_cast<std::size_t>(replicas));
  for (auto& r : records) {
    r.batches = batches;
    r.batch_length = 1.0;
    r.averaged_time = batches;
    r.totals.resize(1000);
    for (int b = 0; b < r.batches; ++b) {
      const double x = value(b);
      r.series.window_time.push_back(x);
      r.series.window_vel.push_back(0);
      r.series.window_vel2.push_back(x);
      r.series.spread.push_back(x);
      r.series.exch_peak.push_back(0);
      r.series.x_cm.push_back(x);
    }
  }
  return records;
}

}  // namespace knudsen::test
