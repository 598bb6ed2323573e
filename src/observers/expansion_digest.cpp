#include "observers/expansion_digest.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace knudsen::observers {

std::uint64_t ExpansionDigest::deeper_than(double depth) const {
  for (int k = 0; k < kDepthMarkCount; ++k)
    if (depth == kDepthMarks[k]) return deeper.at(k);
  throw std::logic_error("ExpansionDigest::deeper_than: " + std::to_string(depth) +
                         " is not one of the depth marks");
}

double ExpansionDigest::deepest_before(double until) const {
  double d = 0;
  for (std::size_t i = 0; i < record_start.size() && record_start[i] < until; ++i)
    d = std::max(d, record_depth[i]);
  return d;
}

ExpansionDigestBuilder::ExpansionDigestBuilder(double merge, double slot)
    : merge_(merge), slot_(slot) {}

void ExpansionDigestBuilder::add(const Expansion& x, double averaged_time) {
  const bool open = std::isnan(x.duration);
  const double end = open ? averaged_time : x.start + x.duration;
  const std::uint64_t i = d_.count++;
  d_.open += open;
  for (int k = 0; k < kDepthMarkCount; ++k) d_.deeper[k] += x.depth >= kDepthMarks[k];
  if (d_.count > d_.stride * kListed) {
    // Every other listed one is a multiple of the doubled stride.
    d_.stride *= 2;
    std::size_t kept = 0;
    for (std::size_t p = 0; p < d_.listed.size(); p += 2, ++kept) {
      d_.listed[kept] = d_.listed[p];
      d_.listed_waiting[kept] = d_.listed_waiting[p];
    }
    d_.listed.resize(kept);
    d_.listed_waiting.resize(kept);
  }
  if (i % d_.stride == 0) {
    d_.listed.push_back(x);
    d_.listed_waiting.push_back(i > 0 ? x.start - last_start_
                                      : std::numeric_limits<double>::quiet_NaN());
  }
  last_start_ = x.start;
  if (x.depth > deepest_) {
    deepest_ = x.depth;
    d_.record_start.push_back(x.start);
    d_.record_depth.push_back(x.depth);
  }
  if (x.depth >= kDeepDepth) {
    if (d_.deep_episodes.empty() || x.start > last_end_ + merge_) d_.deep_episodes.push_back({});
    auto& e = d_.deep_episodes.back();
    if (e.expansions == 0) e.start = x.start;
    ++e.expansions;
    e.into_window += x.depth >= kWindowDepth;
    e.deepest = std::max(e.deepest, x.depth);
    last_end_ = std::max(last_end_, end);  // ends are not negative
    e.end = last_end_;
  }
  if (!(slot_ > 0) || !(x.start >= 0)) return;
  auto first = static_cast<std::int64_t>(std::floor(x.start / slot_));
  auto last = std::max(static_cast<std::int64_t>(std::ceil(end / slot_)), first + 1);
  while (last > kMaxSlots) {
    // Slots of twice the length: the deepest of each pair.
    for (std::size_t s = 0; 2 * s < slots_.size(); ++s)
      slots_[s] = std::max(slots_[2 * s], 2 * s + 1 < slots_.size() ? slots_[2 * s + 1] : 0.0);
    slots_.resize((slots_.size() + 1) / 2);
    slot_ *= 2;
    first = static_cast<std::int64_t>(std::floor(x.start / slot_));
    last = std::max(static_cast<std::int64_t>(std::ceil(end / slot_)), first + 1);
  }
  if (static_cast<std::int64_t>(slots_.size()) < last) slots_.resize(last, 0.0);
  for (auto s = first; s < last; ++s) slots_[s] = std::max(slots_[s], x.depth);
}

ExpansionDigest ExpansionDigestBuilder::digest(double batch_length, int batches) const {
  ExpansionDigest g = d_;
  g.batch_depth.assign(std::max(batches, 0), 0.0);
  if (!(batch_length > 0) || !(slot_ > 0)) return g;
  const double ratio = batch_length / slot_;
  const auto per = static_cast<std::int64_t>(std::llround(ratio));
  if (per < 1 || static_cast<double>(per) != ratio || (per & (per - 1)) != 0)
    throw std::logic_error("ExpansionDigestBuilder: batches of " + std::to_string(batch_length) +
                           " are not a power-of-two multiple of the slots of " +
                           std::to_string(slot_));
  for (std::size_t s = 0; s < slots_.size(); ++s) {
    const auto b = static_cast<std::int64_t>(s) / per;
    if (b < batches) g.batch_depth[b] = std::max(g.batch_depth[b], slots_[s]);
  }
  return g;
}

namespace {
constexpr std::size_t kExpansionFields = 6, kEpisodeFields = 5;
}  // namespace

void ExpansionDigestBuilder::save(StateWriter& out) const {
  for (std::uint64_t v : {d_.count, d_.stride, static_cast<std::uint64_t>(d_.open)}) out.u64(v);
  for (std::uint64_t v : d_.deeper) out.u64(v);
  std::vector<double> listed;
  for (const auto& x : d_.listed)
    listed.insert(listed.end(),
                  {x.start, x.duration, x.depth, x.area, x.trigger_speed, x.trigger_time});
  out.f64s(listed);
  out.f64s(d_.listed_waiting);
  std::vector<double> episodes;
  for (const auto& e : d_.deep_episodes)
    episodes.insert(episodes.end(), {e.start, e.end, static_cast<double>(e.expansions),
                                     static_cast<double>(e.into_window), e.deepest});
  out.f64s(episodes);
  out.f64s(d_.record_start);
  out.f64s(d_.record_depth);
  out.f64s(slots_);
  for (double v : {merge_, slot_, deepest_, last_end_, last_start_}) out.f64(v);
}

void ExpansionDigestBuilder::load(StateReader& in) {
  ExpansionDigest g;
  g.count = in.u64();
  g.stride = in.u64();
  g.open = static_cast<int>(in.u64());
  for (auto& v : g.deeper) v = in.u64();
  const auto listed = in.f64s(StateReader::npos, kListed * kExpansionFields);
  if (listed.size() % kExpansionFields != 0) throw CorruptState("a listed expansion is incomplete");
  for (std::size_t i = 0; i < listed.size(); i += kExpansionFields)
    g.listed.push_back(
        {listed[i], listed[i + 1], listed[i + 2], listed[i + 3], listed[i + 4], listed[i + 5]});
  g.listed_waiting = in.f64s(g.listed.size());
  const auto episodes = in.f64s(StateReader::npos);
  if (episodes.size() % kEpisodeFields != 0) throw CorruptState("a deep episode is incomplete");
  for (std::size_t i = 0; i < episodes.size(); i += kEpisodeFields)
    g.deep_episodes.push_back({episodes[i], episodes[i + 1], static_cast<int>(episodes[i + 2]),
                               static_cast<int>(episodes[i + 3]), episodes[i + 4]});
  g.record_start = in.f64s(StateReader::npos);
  g.record_depth = in.f64s(g.record_start.size());
  slots_ = in.f64s(StateReader::npos, kMaxSlots);
  merge_ = in.f64();
  slot_ = in.f64();
  deepest_ = in.f64();
  last_end_ = in.f64();
  last_start_ = in.f64();
  if (g.stride == 0 || (g.stride & (g.stride - 1)) != 0 || g.listed.size() > kListed)
    throw CorruptState("the expansions' listed sample has no power-of-two stride");
  d_ = std::move(g);
}

ExpansionDigest digest_expansions(const std::vector<Expansion>& xs, double merge,
                                  double batch_length, int batches, double averaged_time) {
  ExpansionDigestBuilder b(merge, batch_length > 0 ? batch_length : 0);
  for (const auto& x : xs) b.add(x, averaged_time);
  return b.digest(batch_length, batches);
}

}  // namespace knudsen::observers
