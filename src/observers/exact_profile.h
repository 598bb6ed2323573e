#pragma once
// Exact time averages of the profiles. Between events a rod flies at constant velocity v, so the
// time it spends in each bin is known exactly: the whole flight time when it stays in one bin,
// length / |v| otherwise. The time integrals of 1, v and v^2 are summed per bin; bins crossed
// completely get the same amount (w / |v|) and are added through a difference array, so a
// flight across the whole tube costs O(1), not O(bins).
//
// A flight that stays in its bin (nearly every flight in the cluster) is not added to the bin
// at once but to its rod's running sums, which go into the bin when the rod leaves it or the
// batch closes: such a flight costs the bin of its end and three additions, not the bins of both
// ends and the bin's sums. The sums are those of adding each flight at once, re-associated (per
// rod, then into the bin), so they agree with them to round-off.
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

  // A free flight of rod `rod`, which must start where its previous one ended (as the engine's
  // do), into the rod's running sums when it stays in the bin they belong to.
  void add_flight(int rod, double x_a, double x_b, double dt, double v) {
    if (in_bin(rod, x_b)) {
      add_in_bin(rod, dt, v);
      return;
    }
    change_bin(rod, x_a, x_b, dt, v);
  }
  // Whether a flight of rod `rod` that ends at x_b stays in the bin of its running sums, and
  // such a flight into them: add_flight's quick path on its own, which calls nothing.
  bool in_bin(int rod, double x_b) const {
    return rod < rod_count_ && key_of(x_b) == rods_[rod].key;
  }
  void add_in_bin(int rod, double dt, double v) { add(rods_[rod], dt, v); }
  // A free flight into the bins at once.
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
  // A contact point lies inside the tube, so its key is not negative (truncation takes any
  // x > -w to 0) and only the last bin needs clamping.
  void add_exchange(double x, double dE) {
    const int key = key_of(x), last = nbins_ - 1;
    current_[key < last ? key : last].exchange += dE;
  }
  // A rod seen at x with velocity v, standing for `weight` time units (snapshot sampling).
  void add_point(double x, double v, double weight) { add(current_[bin_of(x)], weight, v); }

  // Closes the current batch (its length is batch_length()), every rod's running sums in it.
  void close_batch();

  // Everything accumulated (batches, the current batch's sums and difference arrays, the batch
  // length), for checkpoints; load() needs a profile constructed with the same bins.
  void save(StateWriter& out) const;
  void load(StateReader& in);

 private:
  // A rod's flights since it entered bin `key` or since the last flush_rods(); key < 0: none yet.
  struct RodSums {
    int key = -1;
    double time = 0, vel = 0, vel2 = 0;
  };
  // The bin of x before it is clamped into range: equal keys are the same bin.
  int key_of(double x) const { return static_cast<int>(x * inv_w_); }
  int clamped(int key) const { return key < 0 ? 0 : (key >= nbins_ ? nbins_ - 1 : key); }
  int bin_of(double x) const { return clamped(key_of(x)); }
  template <class Sums>
  static void add(Sums& b, double tau, double v) {
    b.time += tau;
    b.vel += tau * v;
    b.vel2 += tau * v * v;
  }
  // The partial-bin share tau of a flight can exceed dt by round-off only.
  static void add(BinSums& b, double tau, double v, double dt) { add(b, tau > dt ? dt : tau, v); }
  void add_crossing(double x_a, double x_b, double dt, double v);
  void change_bin(int rod, double x_a, double x_b, double dt, double v);
  void flush_rod(RodSums& r);
  void flush_rods();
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
  std::vector<RodSums> rods_;     // per rod, grown as rods appear
  int rod_count_ = 0;             // rods_.size(), one compare in add_flight
};

}  // namespace knudsen::observers
