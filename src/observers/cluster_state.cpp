#include "observers/cluster_state.h"

#include <algorithm>

namespace knudsen::observers {

const char* rod_state_name(RodState s) {
  switch (s) {
    case RodState::kOneCommuter:
      return "one_commuter";
    case RodState::kGasBesideCluster:
      return "gas_beside_cluster";
    case RodState::kDenseFluid:
      return "dense_fluid";
    case RodState::kDiluteFluid:
      return "dilute_fluid";
  }
  return "unknown";
}

ClusterState::ClusterState(int N, double L, double d) : enabled_(N >= 2), x1_(L - (N - 1) * d) {}

void ClusterState::add_sample(RodState s) {
  ++samples_;
  state_ = s;
  time_in_[static_cast<int>(s)] += GasCount::kSample;
  window_one_ += s == RodState::kOneCommuter;
  if (samples_ % kWindowSamples != 0) return;
  const bool one = 2 * window_one_ >= kWindowSamples;
  window_one_ = 0;
  const double window_start = windows_ * kWindow;
  ++windows_;
  if (windows_ == 1 || one != stretch_one_) {
    stretch_one_ = one;
    stretch_start_ = window_start;
    stretch_windows_ = 0;
  }
  if (++stretch_windows_ != kPersistWindows) return;
  // A run of the state already held for good, after a visit shorter than kPersist, is no change.
  if (!passages_.empty() && passages_.back().one_commuter == one) return;
  if (passages_.size() < kMaxPassages)
    passages_.push_back({stretch_start_, one});
  else
    ++dropped_;
  if (one && !clustered_) {
    clustered_ = true;
    clustering_ = stretch_start_;
  } else if (!one && clustered_ && !escaped_) {
    escaped_ = true;
    escape_ = stretch_start_;
  }
}

StateRecord ClusterState::record(double averaged) const {
  StateRecord r;
  r.time = std::max(averaged, samples_ * GasCount::kSample);
  r.time_in = time_in_;
  if (enabled_) r.time_in[static_cast<int>(state_)] += r.time - samples_ * GasCount::kSample;
  r.passages = passages_;
  r.passages_dropped = dropped_;
  r.last = state_;
  r.last_delta = last_delta_;
  // Unconfirmed, the first passage lies no earlier than the start of a run of its kind that is
  // still going, and no earlier than the start of the window in progress otherwise.
  const double open = windows_ * kWindow;
  r.clustered = clustered_;
  r.clustering = clustered_ ? clustering_ : (stretch_one_ && windows_ > 0 ? stretch_start_ : open);
  r.escaped = escaped_;
  r.escape = escaped_ ? escape_ : (!stretch_one_ && windows_ > 0 ? stretch_start_ : open);
  return r;
}

void ClusterState::save(StateWriter& out) const {
  out.u64(enabled_);
  out.i64(samples_);
  out.f64s(std::vector<double>(time_in_.begin(), time_in_.end()));
  out.i64(static_cast<int>(state_));
  out.f64(last_delta_);
  out.i64(window_one_);
  out.i64(windows_);
  out.u64(stretch_one_);
  out.f64(stretch_start_);
  out.i64(stretch_windows_);
  out.u64(passages_.size());
  for (const auto& p : passages_) {
    out.f64(p.start);
    out.u64(p.one_commuter);
  }
  out.u64(dropped_);
  out.u64(clustered_);
  out.f64(clustering_);
  out.u64(escaped_);
  out.f64(escape_);
}

void ClusterState::load(StateReader& in) {
  if ((in.u64() != 0) != enabled_) throw CorruptState("the stored rod state is of another N");
  samples_ = in.i64();
  if (samples_ < 0) throw CorruptState("a negative number of state samples");
  const auto t = in.f64s(kRodStates);
  std::copy(t.begin(), t.end(), time_in_.begin());
  const std::int64_t s = in.i64();
  if (s < 0 || s >= kRodStates) throw CorruptState("a rod state that does not exist");
  state_ = static_cast<RodState>(s);
  last_delta_ = in.f64();
  window_one_ = static_cast<int>(in.i64());
  windows_ = in.i64();
  stretch_one_ = in.u64() != 0;
  stretch_start_ = in.f64();
  stretch_windows_ = static_cast<int>(in.i64());
  const std::uint64_t n = in.u64();
  if (n > kMaxPassages) throw CorruptState("more state passages than are kept");
  passages_.clear();
  for (std::uint64_t i = 0; i < n; ++i) {
    const double start = in.f64();
    passages_.push_back({start, in.u64() != 0});
  }
  dropped_ = in.u64();
  clustered_ = in.u64() != 0;
  clustering_ = in.f64();
  escaped_ = in.u64() != 0;
  escape_ = in.f64();
  if (windows_ != samples_ / kWindowSamples || window_one_ < 0 ||
      window_one_ > samples_ % kWindowSamples || !(stretch_start_ >= 0) ||
      stretch_start_ > windows_ * kWindow || stretch_windows_ < 0 || (escaped_ && !clustered_))
    throw CorruptState("the stored rod state does not fit its samples");
}

}  // namespace knudsen::observers
