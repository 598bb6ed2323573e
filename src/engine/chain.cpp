#include "engine/chain.h"

#include <algorithm>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "common/checkpoint_file.h"
#include "common/error.h"

namespace knudsen::engine {

Chain::Chain(const System& sys, std::uint64_t seed)
    : sys_(sys),
      rng_(seed),
      lf_(sys.free_length()),
      epoch_(epoch_length(sys)),
      half_d_(0.5 * sys.d),
      cell_(sys.N + 2, Cell{Gap{0.0, 0.0, 0.0}, Rod{0.0, 0.0, 0.0, 0.0}}),
      tree_(sys.N + 1),
      watch_(sys) {
  sys_.validate();
  for (int i = 0; i < sys.N; ++i) rod(i).offset = 0.5 * sys.d + i * sys.d;
  rod(sys.N).v = -0.0;  // the right wall's sentinel (rod -1's is +0)
  // A valid state that draws no random numbers: all rods at rest, rod 0 at the hot wall and the
  // others packed against the right wall. The init_* functions replace it.
  rod(0).y = 0.0;
  for (int i = 1; i < sys.N; ++i) rod(i).y = lf_;
  reschedule_all();
}

double Chain::rate(int k) const {
  const int N = sys_.N;
  if (k == 0) return rod(0).v;
  if (k == N) return -rod(N - 1).v;
  return rod(k).v - rod(k - 1).v;
}

void Chain::reschedule_all() {
  const int N = sys_.N;
  gap_at(0).g = rod(0).y;
  for (int k = 1; k < N; ++k) gap_at(k).g = std::max(0.0, rod(k).y - rod(k - 1).y);
  gap_at(N).g = std::max(0.0, lf_ - rod(N - 1).y);
  for (int k = 0; k <= N; ++k) {
    gap_at(k).t = now_;
    gap_at(k).rate = rate(k);
    tree_.set(k, collision_time(k));
  }
  for (int i = 0; i < N; ++i) rod(i).t = now_;
  tree_.rebuild();
}

void Chain::new_epoch() {
  const double shift = epoch_ * std::floor(now_ / epoch_);
  const double now = now_ - shift;
  // One pass over the cells: gap k brought up to now and rescheduled, and rod k (the right
  // wall's sentinel for k = N, whose clock nothing reads).
  for (int k = 0; k <= sys_.N; ++k) {
    Cell& c = cell_[k + 1];
    c.gap = Gap{gap(k), now, c.gap.rate};
    tree_.set(k, collision_time(k));
    c.rod.t -= shift;
  }
  for (double& t : last_) t -= shift;
  now_ = now;
  base_ += shift;
  tree_.rebuild();
}

void Chain::set_tc(double tc) {
  require(std::isfinite(tc) && tc >= 0, "tc", ">= 0 (0: the TC model off)", std::to_string(tc));
  tc_ = tc;
  // No rod has collided yet: the first collision of each is inelastic.
  last_.assign(tc > 0 ? sys_.N : 0, -std::numeric_limits<double>::infinity());
}

void Chain::init_homogeneous() {
  // Sorted uniform points in [0, L - N d] are exactly the uniform measure on non-overlapping rod
  // configurations (the rods' excluded length removed).
  std::vector<double> y(sys_.N);
  for (double& yi : y) yi = lf_ * rng_.uniform();
  std::sort(y.begin(), y.end());
  for (int i = 0; i < sys_.N; ++i) rod(i).y = y[i];
  for (int i = 0; i < sys_.N; ++i) {
    double& v = rod(i).v;
    const double speed = sample_hot_wall_speed(rng_, sys_.T0);
    v = rng_.uniform() < 0.5 ? -speed : speed;
  }
  reschedule_all();
}

void Chain::init_cluster() {
  rod(0).y = 0.0;
  rod(0).v = sample_hot_wall_speed(rng_, sys_.T0);
  for (int i = 1; i < sys_.N; ++i) {
    rod(i).y = lf_;
    rod(i).v = 0.0;
  }
  reschedule_all();
}

void Chain::init_state(const std::vector<double>& centres, const std::vector<double>& velocities) {
  if (static_cast<int>(centres.size()) != sys_.N || static_cast<int>(velocities.size()) != sys_.N)
    throw std::invalid_argument("init_state needs N centres and N velocities");
  for (int i = 0; i < sys_.N; ++i) {
    rod(i).y = std::clamp(centres[i] - rod(i).offset, 0.0, lf_);
    if (i > 0 && rod(i).y < rod(i - 1).y)
      throw std::invalid_argument("init_state: rods overlap or are out of order");
    rod(i).v = velocities[i];
  }
  reschedule_all();
}

double Chain::centre(int i) const {
  return x_of(i, std::clamp(y_now(i), 0.0, lf_));
}

double Chain::kinetic_energy() const {
  long double ke = 0;
  for (int i = 0; i < sys_.N; ++i) ke += 0.5L * rod(i).v * rod(i).v;
  return static_cast<double>(ke);
}

double Chain::sum_centres(int first) const {
  double s = 0;
  for (int i = first; i < sys_.N; ++i) s += centre(i);
  return s;
}

void save(StateWriter& out, const Counters& c) {
  out.u64(c.collisions);
  out.u64(c.hot_wall_hits);
  out.u64(c.right_wall_hits);
  out.f80(c.energy_injected);
  out.f80(c.energy_dissipated);
  out.u64(c.elastic_by_tc);
}

Counters load_counters(StateReader& in) {
  Counters c;
  c.collisions = in.u64();
  c.hot_wall_hits = in.u64();
  c.right_wall_hits = in.u64();
  c.energy_injected = in.f80();
  c.energy_dissipated = in.f80();
  c.elastic_by_tc = in.u64();
  return c;
}

void Chain::save(StateWriter& out) const {
  out.u64(static_cast<std::uint64_t>(sys_.N));
  out.f64(base_);
  out.f64(now_);
  // The rods and the gaps as six arrays: the format of a checkpoint and of the state fingerprint,
  // which the layout of the cells in memory does not change.
  const int N = sys_.N;
  out.f64s(column(N, [](const Cell& c) { return c.rod.y; }));
  out.f64s(column(N, [](const Cell& c) { return c.rod.t; }));
  out.f64s(column(N, [](const Cell& c) { return c.rod.v; }));
  out.f64s(column(N + 1, [](const Cell& c) { return c.gap.g; }));
  out.f64s(column(N + 1, [](const Cell& c) { return c.gap.t; }));
  out.f64s(column(N + 1, [](const Cell& c) { return c.gap.rate; }));
  out.f64s(last_);
  std::vector<double> leaves(sys_.N + 1);
  for (int k = 0; k <= sys_.N; ++k) leaves[k] = tree_.time(k);
  out.f64s(leaves);
  std::ostringstream rng;
  rng << rng_.engine();
  out.text(rng.str());
  engine::save(out, counters_);
  out.f64(tc_);
  out.f64(watch_.mark_time());
  out.u64(watch_.mark_collisions());
}

std::uint64_t Chain::fingerprint() const {
  StateWriter w;
  save(w);
  return fnv1a(w.bytes());
}

void Chain::load(StateReader& in) {
  const std::size_t N = static_cast<std::size_t>(sys_.N);
  if (in.u64() != N) throw CorruptState("the stored chain has another number of rods");
  base_ = in.f64();
  now_ = in.f64();
  const std::vector<double> y = in.f64s(N), t = in.f64s(N), v = in.f64s(N);
  for (std::size_t i = 0; i < N; ++i) {
    Rod& r = rod(static_cast<int>(i));
    r = Rod{y[i], t[i], v[i], r.offset};
  }
  const std::vector<double> g = in.f64s(N + 1), gt = in.f64s(N + 1), rate = in.f64s(N + 1);
  for (std::size_t k = 0; k <= N; ++k) gap_at(static_cast<int>(k)) = Gap{g[k], gt[k], rate[k]};
  std::vector<double> last = in.f64s(StateReader::npos, N);
  const std::vector<double> leaves = in.f64s(N + 1);
  for (int k = 0; k <= sys_.N; ++k) tree_.set(k, leaves[k]);
  tree_.rebuild();
  std::istringstream rng(in.text());
  rng >> rng_.engine();
  if (!rng) throw CorruptState("the stored random-number state does not parse");
  counters_ = load_counters(in);
  const double tc = in.f64();
  if (!(tc >= 0) || last.size() != (tc > 0 ? N : 0))
    throw CorruptState("the stored TC state is inconsistent");
  tc_ = tc;
  last_ = std::move(last);
  const double mark_time = in.f64();
  watch_.restore(mark_time, in.u64());
  validate_loaded();
}

// A checksum guards against damage on disk, not against a writer bug; a state that could not
// have been saved is refused here rather than run into wrong numbers.
void Chain::validate_loaded() const {
  if (!std::isfinite(base_) || !(now_ >= 0 && now_ <= 2 * epoch_))
    throw CorruptState("the stored clock is out of range");
  for (int k = 0; k <= sys_.N; ++k) {
    const Gap& a = gap_at(k);
    const bool rod_finite = k == sys_.N || (std::isfinite(rod(k).y) && std::isfinite(rod(k).t) &&
                                            std::isfinite(rod(k).v));
    if (!rod_finite || !std::isfinite(a.g) || !std::isfinite(a.t) || !std::isfinite(a.rate))
      throw CorruptState("a stored rod or gap value is not finite");
  }
  // -inf: a rod that has not collided yet under the TC model.
  if (!std::all_of(last_.begin(), last_.end(), [&](double t) { return t <= now_; }))
    throw CorruptState("a stored TC collision time is not a past time");
  for (int k = 0; k <= sys_.N; ++k)
    if (gap_at(k).g < 0 || gap_at(k).t > now_ || std::isnan(tree_.time(k)))
      throw CorruptState("stored gap " + std::to_string(k) +
                         " is negative, in the future or unscheduled");
  for (int i = 0; i < sys_.N; ++i)
    if (rod(i).t > now_)
      throw CorruptState("stored rod " + std::to_string(i) + " is in the future");
}

}  // namespace knudsen::engine
