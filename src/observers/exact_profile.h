#pragma once
// Exact time averages of the profiles. Between events a rod flies at constant velocity v, so the
// time it spends in each bin is known exactly: the whole flight time when it stays in one bin,
// length / |v| otherwise. The time integrals of 1, v and v^2 are summed per bin; bins crossed
// completely get the same amount (w / |v|) and are added through a difference array, so a
// flight across the whole tube costs O(1), not O(bins).
//
// The run is cut into batches of equal length; each batch keeps its own bin sums, from which
// the standard errors are made by blocking (observers/blocking.h). At most kMaxBatches are
// stored: when they are full, neighbours are merged pairwise and the batch length doubles.
// Every stored quantity is a plain sum, so runs merge exactly.
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "common/state_io.h"

namespace knudsen::observers {

struct BinSums {
  double time = 0;      // integral of dt (the time-integrated number of rods in the bin)
  double vel = 0;       // integral of v dt
  double vel2 = 0;      // integral of v^2 dt
  double exchange = 0;  // kinetic energy gained by right partners in collisions here
  BinSums& operator+=(const BinSums& o) {
    time += o.time;
    vel += o.vel;
    vel2 += o.vel2;
    exchange += o.exchange;
    return *this;
  }
  friend BinSums operator+(BinSums a, const BinSums& b) { return a += b; }
};

class ExactProfile {
 public:
  static constexpr int kMaxBatches = 1024;

  ExactProfile(double length, double bin_width, double batch_length);

  int bins() const { return nbins_; }
  double bin_width() const { return w_; }
  double bin_lo(int k) const { return k * w_; }
  double bin_size(int k) const;  // w, except a shorter last bin
  double batch_length() const { return batch_length_; }
  int batch_count() const { return static_cast<int>(batches_.size() / nbins_); }
  // Sum over the closed batches of bin k, and one batch's sums.
  BinSums total(int k) const;
  const BinSums& batch(int b, int k) const {
    return batches_[static_cast<std::size_t>(b) * nbins_ + k];
  }
  double averaged_time() const { return batch_count() * batch_length_; }

  void add_segment(double x_a, double x_b, double dt, double v) {
    if (!(dt > 0)) return;
    // Most flights (those inside the cluster) stay in their bin: that test needs no ordering of
    // the ends, whose sign would be a branch mispredicted half the time.
    const int ka = bin_of(x_a), kb = bin_of(x_b);
    if (ka == kb) {
      add(current_[ka], dt, v);
      return;
    }
    add_crossing(x_a, x_b, dt, v);
  }
  void add_exchange(double x, double dE) { current_[bin_of(x)].exchange += dE; }
  // A rod seen at x with velocity v, standing for `weight` time units (snapshot sampling).
  void add_point(double x, double v, double weight) { add(current_[bin_of(x)], weight, v); }

  // Closes the current batch (its length is batch_length()).
  void close_batch();

  // Everything accumulated (batches, the current batch's sums and difference arrays, the batch
  // length), for checkpoints; load() needs a profile constructed with the same bins.
  void save(StateWriter& out) const;
  void load(StateReader& in);

 private:
  int bin_of(double x) const {
    int k = static_cast<int>(x * inv_w_);
    return k < 0 ? 0 : (k >= nbins_ ? nbins_ - 1 : k);
  }
  static void add(BinSums& b, double tau, double v) {
    b.time += tau;
    b.vel += tau * v;
    b.vel2 += tau * v * v;
  }
  // The partial-bin share tau of a flight can exceed dt by round-off only.
  static void add(BinSums& b, double tau, double v, double dt) { add(b, tau > dt ? dt : tau, v); }
  void add_crossing(double x_a, double x_b, double dt, double v);
  void merge_pairs();
  void clear_current();

  double length_, w_, inv_w_;
  int nbins_;
  double batch_length_;
  std::vector<BinSums> current_, diff_;
  // How many flights begin crossing bins completely at k, minus how many stop: its prefix sum is
  // exact, and where it is zero the running float sum is reset, so that bins no rod crossed get
  // exactly zero and not the round-off of additions and subtractions elsewhere.
  std::vector<std::int64_t> crossings_;
  std::vector<BinSums> batches_;  // batch-major
};

}  // namespace knudsen::observers
