#include "observers/gas_count.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace knudsen::observers {

GasCount::GasCount(int N, double L, double d, double T0)
    : enabled_(N >= 2),
      rods_(N),
      gap_(kGapFraction * (L - (N - 1) * d)),
      free_length_(L - N * d),
      margin_(1e-9 * L),
      interval_(kSample * L / std::sqrt(T0)),
      inv_t0_(std::sqrt(T0) / L),
      recent_(kHoldSamples),
      time_at_k_(kMaxK + 1) {}

int GasCount::held_k() const {
  if (recent_.empty()) return 1;  // a count that records nothing
  return 1 + static_cast<int>(*std::max_element(recent_.begin(), recent_.end()));
}

void GasCount::add_sample(int separated) {
  recent_[samples_ % kHoldSamples] = separated;
  ++samples_;
  k_ = held_k();
  time_at_k_[bin(k_)] += kSample;
  const double interval_start = (samples_ - 1) * kSample;
  if (k_ >= 2) {
    if (!open_) {
      current_ = {interval_start, std::numeric_limits<double>::quiet_NaN(), k_, {}};
      open_ = true;
    }
    current_.k_max = std::max(current_.k_max, k_);
    current_.time_at_k.resize(std::max<std::size_t>(current_.time_at_k.size(), bin(k_)));
    current_.time_at_k[bin(k_) - 1] += kSample;
    last_high_end_ = interval_start + kSample;
  } else if (open_ && interval_start + kSample - last_high_end_ > kMerge) {
    current_.duration = last_high_end_ - current_.start;
    if (episodes_.size() < kMaxEpisodes)
      episodes_.push_back(current_);
    else
      ++dropped_;
    open_ = false;
  }
}

GasRecord GasCount::record(double averaged) const {
  GasRecord r{averaged * inv_t0_, time_at_k_, episodes_, dropped_};
  if (!enabled_) return r;
  const double tail = std::max(0.0, r.time - samples_ * kSample);
  r.time_at_k[bin(k_)] += tail;
  if (open_) {
    // At the end an episode whose last rod has rejoined (k = 1 since last_high_end_) has ended,
    // unless a return within kMerge would have continued it; one still at k >= 2 is open.
    GasEpisode e = current_;
    if (k_ >= 2)
      e.time_at_k[bin(k_) - 1] += tail;
    else
      e.duration = last_high_end_ - e.start;
    if (r.episodes.size() < kMaxEpisodes)
      r.episodes.push_back(e);
    else
      ++r.episodes_dropped;
  }
  return r;
}

void GasCount::save(StateWriter& out) const {
  out.u64(enabled_);
  out.i64(samples_);
  out.i64s(recent_);
  out.f64s(time_at_k_);
  out.u64(episodes_.size() + (open_ ? 1 : 0));
  auto episode = [&](const GasEpisode& e) {
    out.f64(e.start);
    out.f64(e.duration);
    out.i64(e.k_max);
    out.f64s(e.time_at_k);
  };
  for (const auto& e : episodes_) episode(e);
  if (open_) episode(current_);
  out.u64(open_);
  out.f64(last_high_end_);
  out.u64(dropped_);
}

void GasCount::load(StateReader& in) {
  if ((in.u64() != 0) != enabled_) throw CorruptState("the stored gas count is of another N");
  samples_ = in.i64();
  if (samples_ < 0) throw CorruptState("a negative number of gas samples");
  recent_ = in.i64s(recent_.size());
  for (std::int64_t s : recent_)
    if (s < 0 || s >= rods_) throw CorruptState("a separated rod that does not exist");
  time_at_k_ = in.f64s(time_at_k_.size());
  const std::uint64_t stored = in.u64();
  if (stored > kMaxEpisodes + 1) throw CorruptState("more gas episodes than are kept");
  std::vector<GasEpisode> all;
  for (std::uint64_t i = 0; i < stored; ++i) {
    GasEpisode e;
    e.start = in.f64();
    e.duration = in.f64();
    const std::int64_t k_max = in.i64();
    if (k_max < 2 || k_max > rods_) throw CorruptState("a gas episode's largest k is out of range");
    e.k_max = static_cast<int>(k_max);
    e.time_at_k = in.f64s(static_cast<std::size_t>(bin(e.k_max)));
    all.push_back(std::move(e));
  }
  open_ = in.u64() != 0;
  last_high_end_ = in.f64();
  dropped_ = in.u64();
  if (open_ && all.empty()) throw CorruptState("an open gas episode that was never begun");
  if (open_) {
    current_ = all.back();
    all.pop_back();
  }
  if (all.size() > kMaxEpisodes) throw CorruptState("more gas episodes than are kept");
  episodes_ = std::move(all);
  k_ = held_k();
  if ((k_ >= 2 && !open_) || (open_ && k_ > current_.k_max) ||
      !(last_high_end_ >= 0 && last_high_end_ <= samples_ * kSample))
    throw CorruptState("the stored gas episode does not fit the held samples");
}

}  // namespace knudsen::observers
