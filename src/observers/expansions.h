#pragma once
// The cluster's expansions, recorded from the two rods that make them: the commuter (rod 0) and
// the cluster's leftmost rod (rod 1; rod 2 in the paper's numbering).
//
// Definitions (the same for any N, L and d; depths are fractions of the free length):
//   depth D(t)   how far the cluster's left edge (rod 1's left side) lies left of the packed
//                boundary x1 = L - (N - 1) d, as a fraction of x1: D = (x1 - x_edge) / x1, so
//                D = 0 for a packed cluster and D -> 1 when the edge reaches the hot wall.
//   launch       the commuter leaving the hot wall with speed u (in sqrt(T0/m));
//   arrival      where that flight ends, on rod 1: the depth the cluster had expanded to while
//                the commuter was on its way. A slow launch gives the cluster time to expand.
//   expansion    an excursion of D above kThreshold = 0.1, ending when D falls back below half
//                of it (the hysteresis keeps one expansion from being counted as many
//                crossings); its trigger is the last launch before it began. 0.1 x1 is well
//                beyond the edge's ordinary breathing in the paper's scenes (its median depth is
//                1-4% of x1 for N = 187 and 567, 4% for N = 20 at e = 0.99), and it is the
//                length of the dilute window (2 <= x~ <= 0.1 x~1): an expansion that deep
//                shortens the commuter's range by as much as the window is long.
// D(t) is linear within a free flight, so the time spent in each depth bin is exact.
#include <cstdint>
#include <vector>

#include "common/state_io.h"
#include "observers/expansion_digest.h"

namespace knudsen::observers {

class ExpansionRecorder {
 public:
  static constexpr double kThreshold = kExpansionThreshold;  // D that starts one (10% of x1)
  // Depth bins: [0, 1e-5), then 10 per decade up to 1; launch-speed bins: 10 per decade from
  // 1e-4 to 10 sqrt(T0), plus one bin for slower ones.
  static constexpr int kDepthBins = 51, kSpeedBins = 51;
  static double depth_bin_lo(int k);  // lower edge (bin 0: 0)
  static double speed_bin_lo(int k);
  static int depth_bin(double D);
  static int speed_bin(double u);

  ExpansionRecorder() = default;
  // The packed boundary x1 = L - (N - 1) d and d; N < 2 records nothing. `merge` and `slot` are
  // the digest's (observers/expansion_digest.h), in time units: the deep episodes' merge time
  // and the profile's first batch length.
  ExpansionRecorder(int N, double L, double d, double T0, double merge, double slot);

  // The rods whose flights it follows: the commuter (0) and the cluster's edge (1).
  static bool follows(int i) { return i < 2; }
  void segment(int i, double x_a, double x_b, double dt, double v) {
    if (!enabled_) return;
    if (i == 1) edge_segment(x_a - half_d_, x_b - half_d_, dt);
    if (i == 0) commuter_segment(x_a, x_b, dt, v);
  }

  // Time-weighted depth distribution (time units per bin) and, per launch-speed bin, launches,
  // flights that arrived (the last may not have), the sum and the largest of their arrival
  // depths.
  std::vector<double> depth_time, launches, arrivals, arrival_sum, arrival_max;
  // The expansions' digest after `averaged` time units of averaging (at or after the last flight
  // followed), with the batch marks of `batches` batches of `batch_length`.
  ExpansionDigest digest(double averaged, double batch_length, int batches) const;
  bool in_expansion() const { return open_; }

  void save(StateWriter& out) const;
  void load(StateReader& in);

 private:
  void edge_segment(double e_a, double e_b, double dt);
  void commuter_segment(double x_a, double x_b, double dt, double v);
  void add_depth_time(double D_a, double D_b, double dt);
  void finish_trip();
  void settle();

  bool enabled_ = false;
  double x1_ = 0, half_d_ = 0, inv_x1_ = 0, wall_x_ = 0, inv_sqrt_T0_ = 0;
  double edge_clock_ = 0, commuter_clock_ = 0;
  bool open_ = false;
  // The commuter's current rightward flight: its speed, start time and where it has got to.
  bool on_trip_ = false;
  double trip_speed_ = 0, trip_start_ = 0, trip_x_ = 0;
  ExpansionDigestBuilder digest_;
  // The expansions not yet in the digest: those that began at or after the commuter's clock,
  // whose trigger its flight in progress may still set, and the open one, always the last.
  std::vector<Expansion> pending_;
};

}  // namespace knudsen::observers
