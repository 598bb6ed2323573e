#include "observers/expansions.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace knudsen::observers {

namespace {
constexpr double kDecades = 5, kPerDecade = 10;  // depth bins 1e-5 .. 1
constexpr double kSpeedLo = 1e-4;                // speed bins 1e-4 .. 10
}  // namespace

double ExpansionRecorder::depth_bin_lo(int k) {
  return k == 0 ? 0.0 : std::pow(10.0, -kDecades + (k - 1) / kPerDecade);
}
double ExpansionRecorder::speed_bin_lo(int k) {
  return k == 0 ? 0.0 : kSpeedLo * std::pow(10.0, (k - 1) / kPerDecade);
}
int ExpansionRecorder::depth_bin(double D) {
  if (!(D >= std::pow(10.0, -kDecades))) return 0;
  const int k = 1 + static_cast<int>(std::floor((std::log10(D) + kDecades) * kPerDecade));
  return std::clamp(k, 1, kDepthBins - 1);
}
int ExpansionRecorder::speed_bin(double u) {
  if (!(u >= kSpeedLo)) return 0;
  const int k = 1 + static_cast<int>(std::floor(std::log10(u / kSpeedLo) * kPerDecade));
  return std::clamp(k, 1, kSpeedBins - 1);
}

ExpansionRecorder::ExpansionRecorder(int N, double L, double d, double T0, double merge,
                                     double slot)
    : depth_time(kDepthBins),
      launches(kSpeedBins),
      arrivals(kSpeedBins),
      arrival_sum(kSpeedBins),
      arrival_max(kSpeedBins),
      enabled_(N >= 2),
      x1_(L - (N - 1) * d),
      half_d_(0.5 * d),
      inv_x1_(1.0 / (L - (N - 1) * d)),
      wall_x_(0.5 * d),
      inv_sqrt_T0_(1.0 / std::sqrt(T0)),
      digest_(merge, slot) {}

void ExpansionRecorder::add_depth_time(double D_a, double D_b, double dt) {
  int ka = depth_bin(D_a), kb = depth_bin(D_b);
  if (ka == kb) {
    depth_time[ka] += dt;
    return;
  }
  double lo = D_a, hi = D_b;
  if (ka > kb) std::swap(ka, kb), std::swap(lo, hi);
  const double per_depth = dt / (hi - lo);
  for (int k = ka; k <= kb; ++k) {
    const double a = std::max(lo, depth_bin_lo(k));
    const double b = k + 1 < kDepthBins ? std::min(hi, depth_bin_lo(k + 1)) : hi;
    if (b > a) depth_time[k] += (b - a) * per_depth;
  }
}

void ExpansionRecorder::edge_segment(double e_a, double e_b, double dt) {
  const double t_a = edge_clock_;
  edge_clock_ += dt;
  if (!(dt > 0)) return;
  const double D_a = std::max(0.0, (x1_ - e_a) * inv_x1_),
               D_b = std::max(0.0, (x1_ - e_b) * inv_x1_);
  add_depth_time(D_a, D_b, dt);
  // Where along this flight D crosses `level` (the fraction of dt), when it does.
  auto crossing = [&](double level) { return (level - D_a) / (D_b - D_a); };
  if (!open_ && D_b > kThreshold) {
    const double f = D_a > kThreshold ? 0.0 : crossing(kThreshold);
    Expansion x;
    x.start = t_a + f * dt;
    x.duration = std::numeric_limits<double>::quiet_NaN();
    x.trigger_speed = trip_speed_ * inv_sqrt_T0_;
    x.trigger_time = trip_start_;
    x.depth = D_b;
    x.area = 0.5 * (D_b + (f > 0 ? kThreshold : D_a)) * (1 - f) * dt;
    pending_.push_back(x);
    open_ = true;
    return;
  }
  if (!open_) return;
  Expansion& x = pending_.back();
  x.depth = std::max(x.depth, std::max(D_a, D_b));
  if (D_b < 0.5 * kThreshold) {
    const double f = crossing(0.5 * kThreshold);
    x.area += 0.5 * (D_a + 0.5 * kThreshold) * f * dt;
    x.duration = t_a + f * dt - x.start;
    open_ = false;
    settle();
  } else {
    x.area += 0.5 * (D_a + D_b) * dt;
  }
}

void ExpansionRecorder::finish_trip() {
  // The flight ended on rod 1: its left side touched the commuter's right side.
  const double D = std::max(0.0, (x1_ - (trip_x_ + half_d_)) * inv_x1_);
  const int k = speed_bin(trip_speed_ * inv_sqrt_T0_);
  arrivals[k] += 1;
  arrival_sum[k] += D;
  arrival_max[k] = std::max(arrival_max[k], D);
  on_trip_ = false;
}

void ExpansionRecorder::commuter_segment(double x_a, double x_b, double dt, double v) {
  const double t_a = commuter_clock_;
  commuter_clock_ += dt;
  if (!(dt > 0)) return;
  if (on_trip_ && v != trip_speed_) finish_trip();
  if (on_trip_) {  // the same flight, cut by an observer's stop
    trip_x_ = x_b;
    settle();
    return;
  }
  // A flight starting at the hot wall, to the right: a launch. (Only a launch leaves the wall;
  // a stop that cuts a flight exactly there has dt = 0 and was skipped.)
  if (v > 0 && x_a <= wall_x_) {
    on_trip_ = true;
    trip_speed_ = v;
    trip_start_ = t_a;
    trip_x_ = x_b;
    launches[speed_bin(v * inv_sqrt_T0_)] += 1;
    // The flight is reported only when it ends, after expansions that began during it: they
    // were triggered by this launch, the latest before them.
    for (auto it = pending_.rbegin(); it != pending_.rend() && it->start >= t_a; ++it) {
      it->trigger_speed = v * inv_sqrt_T0_;
      it->trigger_time = t_a;
    }
  }
  settle();
}

void ExpansionRecorder::settle() {
  // A later launch sets the trigger of the expansions that began at or after its start, which
  // is not before the commuter's clock: those that began before it are final.
  std::size_t done = 0;
  const std::size_t closed = pending_.size() - (open_ ? 1 : 0);
  while (done < closed && pending_[done].start < commuter_clock_) digest_.add(pending_[done++], 0);
  pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(done));
}

ExpansionDigest ExpansionRecorder::digest(double averaged, double batch_length, int batches) const {
  ExpansionDigestBuilder all = digest_;
  for (const auto& x : pending_) all.add(x, averaged);
  return all.digest(batch_length, batches);
}

void ExpansionRecorder::save(StateWriter& out) const {
  out.u64(enabled_);
  for (const auto* v : {&depth_time, &launches, &arrivals, &arrival_sum, &arrival_max})
    out.f64s(*v);
  std::vector<double> flat;
  for (const auto& x : pending_)
    flat.insert(flat.end(),
                {x.start, x.duration, x.depth, x.area, x.trigger_speed, x.trigger_time});
  out.f64s(flat);
  digest_.save(out);
  for (double v : {edge_clock_, commuter_clock_, trip_speed_, trip_start_, trip_x_}) out.f64(v);
  out.u64(open_);
  out.u64(on_trip_);
}

void ExpansionRecorder::load(StateReader& in) {
  if ((in.u64() != 0) != enabled_) throw CorruptState("the stored expansions are of another N");
  // A recorder of N < 2 has empty histograms.
  depth_time = in.f64s(depth_time.size());
  for (auto* v : {&launches, &arrivals, &arrival_sum, &arrival_max}) *v = in.f64s(v->size());
  const std::vector<double> flat = in.f64s(StateReader::npos);
  if (flat.size() % 6 != 0) throw CorruptState("a stored expansion is incomplete");
  pending_.clear();
  for (std::size_t i = 0; i < flat.size(); i += 6)
    pending_.push_back({flat[i], flat[i + 1], flat[i + 2], flat[i + 3], flat[i + 4], flat[i + 5]});
  digest_.load(in);
  edge_clock_ = in.f64();
  commuter_clock_ = in.f64();
  trip_speed_ = in.f64();
  trip_start_ = in.f64();
  trip_x_ = in.f64();
  open_ = in.u64() != 0;
  on_trip_ = in.u64() != 0;
  if (open_ && pending_.empty()) throw CorruptState("an open expansion that was never begun");
}

}  // namespace knudsen::observers
