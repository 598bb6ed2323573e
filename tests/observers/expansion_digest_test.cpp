// The bounded digest of a replica's expansions: thinning, deep episodes, the running deepest and
// the batch marks, on lists with known answers; the same in two time units; through JSON, and
// from the full list of an older result.
#include "observers/expansion_digest.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "approx.h"
#include "common/output.h"
#include "observers/gas_count.h"
#include "runs/result_json.h"

using namespace knudsen;
using knudsen::test::approx;
using Ex = observers::Expansion;

namespace {

// Shallow expansions (0.15) every 10 time units, and two bunches of deep ones (0.6, one of
// them 0.95): three 100 apart from 5000, three 100 apart from 50000; the last one open.
// `unit` scales every time.
std::vector<Ex> bunched(double unit) {
  std::vector<Ex> xs;
  for (int i = 0; i < 3000; ++i) xs.push_back({10.0 * i * unit, 2.0 * unit, 0.15, 0, 1, 0});
  for (double first : {5000.0, 50000.0})
    for (int i = 0; i < 3; ++i)
      xs.push_back({(first + 100 * i) * unit, 20 * unit, i == 1 ? 0.95 : 0.6, 0, 1, 0});
  std::stable_sort(xs.begin(), xs.end(),
                   [](const Ex& a, const Ex& b) { return a.start < b.start; });
  xs.back().duration = NAN;
  return xs;
}

constexpr double kAveraged = 1e5, kMerge = 1e3, kBatch = 1e3;
constexpr int kBatches = 100;

observers::ExpansionDigest digest(double unit) {
  return observers::digest_expansions(bunched(unit), kMerge * unit, kBatch * unit, kBatches,
                                      kAveraged * unit);
}

}  // namespace

TEST_CASE("The digest counts every expansion and lists every stride-th one", "[observers]") {
  const auto g = digest(1.0);
  CHECK(g.count == 3006);
  CHECK(g.open == 1);
  // 3006 > 4 x 512, <= 8 x 512.
  CHECK(g.stride == 8);
  REQUIRE(g.listed.size() == 376);
  const auto xs = bunched(1.0);
  for (std::size_t i = 1; i < g.listed.size(); ++i) {
    INFO("listed " << i);
    CHECK(g.listed[i].start == xs[8 * i].start);
    CHECK(g.listed_waiting[i] == approx(xs[8 * i].start - xs[8 * i - 1].start));
  }
  CHECK(std::isnan(g.listed_waiting[0]));
  CHECK(g.deeper_than(0.1) == 3006);
  CHECK(g.deeper_than(observers::kDeepDepth) == 6);
  CHECK(g.deeper_than(observers::kWindowDepth) == 2);
  CHECK_THROWS_AS(g.deeper_than(0.3), std::logic_error);
}

TEST_CASE("Deep expansions closer than the merge time are one episode", "[observers]") {
  const auto g = digest(1.0);
  REQUIRE(g.deep_episodes.size() == 2);
  CHECK(g.deep_episodes[0].start == 5000);
  CHECK(g.deep_episodes[0].end == approx(5220));
  CHECK(g.deep_episodes[0].expansions == 3);
  CHECK(g.deep_episodes[0].into_window == 1);
  CHECK(g.deep_episodes[0].deepest == 0.95);
  // The last expansion is open: its episode ends with the averaging.
  CHECK(g.deep_episodes[1].end == kAveraged);
}

TEST_CASE("The running deepest gives the deepest expansion of any prefix", "[observers]") {
  const auto g = digest(1.0);
  CHECK(g.deepest_before(0) == 0);
  CHECK(g.deepest_before(5000) == 0.15);
  CHECK(g.deepest_before(5050) == 0.6);
  CHECK(g.deepest_before(kAveraged) == 0.95);
}

TEST_CASE("Each batch holds the deepest expansion that overlaps it", "[observers]") {
  const auto g = digest(1.0);
  REQUIRE(g.batch_depth.size() == kBatches);
  CHECK(g.batch_depth[4] == 0.15);
  CHECK(g.batch_depth[5] == 0.95);   // the first bunch, 5000-5220
  CHECK(g.batch_depth[29] == 0.15);  // the shallow ones end at 29992
  CHECK(g.batch_depth[30] == 0);
  CHECK(g.batch_depth[50] == 0.95);
  CHECK(g.batch_depth[99] == 0.6);  // the open one runs to the end
}

TEST_CASE("The digest is the same in two time units", "[observers]") {
  const auto a = digest(1.0), b = digest(2.5);
  CHECK(a.count == b.count);
  CHECK(a.stride == b.stride);
  CHECK(a.batch_depth == b.batch_depth);
  REQUIRE(a.deep_episodes.size() == b.deep_episodes.size());
  for (std::size_t i = 0; i < a.deep_episodes.size(); ++i) {
    CHECK(b.deep_episodes[i].start == approx(2.5 * a.deep_episodes[i].start));
    CHECK(b.deep_episodes[i].end == approx(2.5 * a.deep_episodes[i].end));
    CHECK(b.deep_episodes[i].expansions == a.deep_episodes[i].expansions);
  }
}

TEST_CASE("A record reads back the digest it wrote, and digests an older result's full list",
          "[observers]") {
  runs::ReplicaRecord r;
  r.averaged_time = kAveraged;
  r.batch_length = kBatch;
  r.series.window_time.assign(kBatches, 1.0);
  for (auto* v : {&r.series.window_vel, &r.series.window_vel2, &r.series.spread,
                  &r.series.exch_peak, &r.series.x_cm})
    v->assign(kBatches, 0.0);
  r.expansions = digest(1.0);
  auto j = nlohmann::json::parse(runs::record_to_json(r).dump());
  const auto back = runs::record_from_json(j, "test", kMerge / observers::GasCount::kMerge);
  auto same = [](const observers::ExpansionDigest& a, const observers::ExpansionDigest& b) {
    CHECK(a.count == b.count);
    CHECK(a.open == b.open);
    CHECK(a.stride == b.stride);
    CHECK(a.deeper == b.deeper);
    CHECK(a.listed.size() == b.listed.size());
    CHECK(a.deep_episodes.size() == b.deep_episodes.size());
    CHECK(a.record_depth == b.record_depth);
    CHECK(a.batch_depth == b.batch_depth);
  };
  same(back.expansions, r.expansions);
  // An older result: the full list where the digest is now.
  auto& x = j.at("expansions");
  x.erase("digest");
  std::vector<double> start, duration, depth, zero;
  for (const auto& e : bunched(1.0)) {
    start.push_back(e.start);
    duration.push_back(e.duration);
    depth.push_back(e.depth);
    zero.push_back(0);
  }
  x["list"] = {{"start", start},        {"duration", numbers_or_null(duration)},
               {"depth", depth},        {"area", zero},
               {"trigger_speed", zero}, {"trigger_time", zero}};
  same(runs::record_from_json(j, "test", kMerge / observers::GasCount::kMerge).expansions,
       r.expansions);
}

TEST_CASE(
    "Built one expansion at a time, with slots that double, the digest is the one made at once",
    "[observers]") {
  // Slots of 1 time unit would need 1e5 of them: they double to 32, and the batches of 1e3
  // are 31.25 of those... so the batches here are 1024, a power-of-two multiple.
  const auto xs = bunched(1.0);
  observers::ExpansionDigestBuilder b(kMerge, 1.0);
  for (const auto& x : xs) b.add(x, kAveraged);
  const double batch = 1024;
  const int batches = static_cast<int>(kAveraged / batch);
  const auto g = b.digest(batch, batches);
  const auto want = observers::digest_expansions(xs, kMerge, batch, batches, kAveraged);
  CHECK(g.count == want.count);
  CHECK(g.open == want.open);
  CHECK(g.stride == want.stride);
  CHECK(g.deeper == want.deeper);
  CHECK(g.listed.size() == want.listed.size());
  CHECK(g.record_depth == want.record_depth);
  CHECK(g.batch_depth == want.batch_depth);
  REQUIRE(g.deep_episodes.size() == want.deep_episodes.size());
  for (std::size_t i = 0; i < g.deep_episodes.size(); ++i)
    CHECK(g.deep_episodes[i].end == want.deep_episodes[i].end);
  // Batches that are not a power-of-two multiple of the slots are a programming error.
  CHECK_THROWS_AS(b.digest(1000, 100), std::logic_error);
}
