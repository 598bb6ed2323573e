#include "observers/exact_profile.h"

#include <algorithm>
#include <cmath>

namespace knudsen::observers {

ExactProfile::ExactProfile(double length, double bin_width, double batch_length)
    : length_(length), w_(bin_width), inv_w_(1.0 / bin_width), batch_length_(batch_length) {
  // A bin width that divides L up to round-off gives exactly L / w bins.
  nbins_ = static_cast<int>(std::ceil(length / bin_width * (1 - 1e-12)));
  if (nbins_ < 1) nbins_ = 1;
  clear_current();
}

void ExactProfile::clear_current() {
  current_.assign(nbins_, BinSums{});
  diff_.assign(nbins_, BinSums{});
  crossings_.assign(nbins_, 0);
}

double ExactProfile::bin_size(int k) const {
  return k == nbins_ - 1 ? length_ - k * w_ : w_;
}

void ExactProfile::flush_rod(RodSums& r) {
  if (r.key < 0 || r.time == 0) return;  // no bin yet, or nothing since the last flush
  BinSums& b = current_[clamped(r.key)];
  b.time += r.time;
  b.vel += r.vel;
  b.vel2 += r.vel2;
  r = RodSums{r.key};
}

void ExactProfile::flush_rods() {
  for (RodSums& r : rods_) flush_rod(r);
}

void ExactProfile::change_bin(int rod, double x_a, double x_b, double dt, double v) {
  if (rod >= rod_count_) {
    rods_.resize(rod + 1);
    rod_count_ = rod + 1;
  }
  RodSums& r = rods_[rod];
  flush_rod(r);
  r.key = key_of(x_b);
  if (!(dt > 0)) return;
  if (bin_of(x_a) == clamped(r.key)) {
    add(r, dt, v);
    return;
  }
  add_crossing(x_a, x_b, dt, v);
}

void ExactProfile::add_crossing(double x_a, double x_b, double dt, double v) {
  // Ordered without a branch: the direction of a flight is a coin toss.
  const double lo = std::min(x_a, x_b), hi = std::max(x_a, x_b);
  const int ia = bin_of(lo), ib = bin_of(hi);
  const double inv = 1.0 / (v < 0 ? -v : v);
  add(current_[ia], ((ia + 1) * w_ - lo) * inv, v, dt);
  add(current_[ib], (hi - ib * w_) * inv, v, dt);
  if (ib > ia + 1) {
    const double tau = w_ * inv;
    ++crossings_[ia + 1];
    --crossings_[ib];
    diff_[ia + 1].time += tau;
    diff_[ia + 1].vel += tau * v;
    diff_[ia + 1].vel2 += tau * v * v;
    diff_[ib].time -= tau;
    diff_[ib].vel -= tau * v;
    diff_[ib].vel2 -= tau * v * v;
  }
}

BinSums ExactProfile::total(int k) const {
  BinSums s;
  for (int b = 0; b < batch_count(); ++b) {
    s += batch(b, k);
  }
  return s;
}

void ExactProfile::close_batch() {
  flush_rods();
  if (batch_count() == kMaxBatches) merge_pairs();
  // Room for every batch at once: a run fills all of them, and growing by doubling would copy
  // the batches and touch fresh pages each time (a tenth of a second per replica here).
  const std::size_t most = static_cast<std::size_t>(kMaxBatches) * nbins_;
  if (batches_.capacity() < most) batches_.reserve(most);
  BinSums run;
  std::int64_t crossing = 0;
  for (int k = 0; k < nbins_; ++k) {
    crossing += crossings_[k];
    run += diff_[k];  // the difference arrays carry no exchange
    if (crossing == 0) run = BinSums{};
    batches_.push_back(current_[k] + run);
  }
  clear_current();
}

void ExactProfile::merge_pairs() {
  const int half = batch_count() / 2;
  for (int b = 0; b < half; ++b)
    for (int k = 0; k < nbins_; ++k) {
      batches_[static_cast<std::size_t>(b) * nbins_ + k] = batch(2 * b, k) + batch(2 * b + 1, k);
    }
  batches_.resize(static_cast<std::size_t>(half) * nbins_);
  batch_length_ *= 2;
}

namespace {

void save_sums(StateWriter& out, const std::vector<BinSums>& v) {
  out.u64(v.size());
  for (const BinSums& b : v) {
    out.f64(b.time);
    out.f64(b.vel);
    out.f64(b.vel2);
    out.f64(b.exchange);
  }
}

std::vector<BinSums> load_sums(StateReader& in, std::size_t expected, std::size_t max) {
  const std::uint64_t n = in.u64();
  if ((expected != StateReader::npos && n != expected) || n > max)
    throw CorruptState("a stored profile has the wrong number of bins or batches");
  std::vector<BinSums> v(static_cast<std::size_t>(n));
  for (BinSums& b : v) {
    b.time = in.f64();
    b.vel = in.f64();
    b.vel2 = in.f64();
    b.exchange = in.f64();
  }
  return v;
}

}  // namespace

void ExactProfile::save(StateWriter& out) const {
  out.u64(static_cast<std::uint64_t>(nbins_));
  out.f64(batch_length_);
  save_sums(out, current_);
  save_sums(out, diff_);
  out.i64s(crossings_);
  save_sums(out, batches_);
  std::vector<std::int64_t> keys;
  std::vector<double> sums;
  for (const RodSums& r : rods_) {
    keys.push_back(r.key);
    sums.insert(sums.end(), {r.time, r.vel, r.vel2});
  }
  out.i64s(keys);
  out.f64s(sums);
}

void ExactProfile::load(StateReader& in) {
  const std::size_t bins = static_cast<std::size_t>(nbins_);
  if (in.u64() != bins) throw CorruptState("the stored profile has another number of bins");
  batch_length_ = in.f64();
  current_ = load_sums(in, bins, bins);
  diff_ = load_sums(in, bins, bins);
  crossings_ = in.i64s(bins);
  batches_ = load_sums(in, StateReader::npos, bins * kMaxBatches);
  if (batches_.size() % bins != 0) throw CorruptState("the stored profile has a partial batch");
  const std::vector<std::int64_t> keys = in.i64s(StateReader::npos);
  const std::vector<double> sums = in.f64s(3 * keys.size());
  rods_.assign(keys.size(), RodSums{});
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (keys[i] < -1 || keys[i] > nbins_) throw CorruptState("a stored rod is in no bin");
    rods_[i] = RodSums{static_cast<int>(keys[i]), sums[3 * i], sums[3 * i + 1], sums[3 * i + 2]};
  }
  rod_count_ = static_cast<int>(rods_.size());
}

}  // namespace knudsen::observers
