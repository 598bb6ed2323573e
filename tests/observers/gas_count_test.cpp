// The count of rods in the gas on constructed configurations, on sample sequences whose k is known,
// across a checkpoint, and on a real run of the paper's N = 187.
#include "observers/gas_count.h"

#include <cmath>
#include <numeric>
#include <vector>

#include "approx.h"
#include "engine/chain.h"
#include "runs/replica.h"

using namespace knudsen;
using knudsen::test::approx;
using G = observers::GasCount;

namespace {

// N = 6 rods in L = 100 d, d = 1: x1 = 95, so a rod is separated beyond a gap of 9.5.
constexpr int kN = 6;
constexpr double kL = 100, kD = 1;

// A chain of kN rods at rest: rods 0..gas-1 at the given centres, the others packed against
// the right wall.
engine::Chain configuration(const std::vector<double>& gas_centres) {
  engine::Chain chain({kN, kL, kD, 0.99, 1.0}, 1);
  std::vector<double> x(kN);
  for (int i = 0; i < kN; ++i)
    x[i] =
        i < static_cast<int>(gas_centres.size()) ? gas_centres[i] : kL - kD / 2 - (kN - 1 - i) * kD;
  chain.init_state(x, std::vector<double>(kN, 0.0));
  return chain;
}

// The k of one sample of `chain`, in a fresh count.
int k_of(const engine::Chain& chain) {
  G count(kN, kL, kD, 1.0);
  count.sample(chain);
  return count.k();
}

double sum(const std::vector<double>& v) {
  return std::accumulate(v.begin(), v.end(), 0.0);
}

}  // namespace

namespace {
// Samples at k = 1 that separate two episodes: longer than kMerge once the hold has run out.
constexpr int kApart = static_cast<int>(G::kMerge / G::kSample) + G::kHoldSamples + 1;
}  // namespace

TEST_CASE("The gas rods are those left of the last gap wider than a tenth of x1",
          "[observers][gas]") {
  // With rods 0 and 1 placed, the cluster's leftmost rod (rod 2) has its centre at
  // L - d/2 - 3 d = 96.5, its left side at 96.
  SECTION("the commuter and one rod far in the gas, the cluster packed, give k = 2") {
    const auto chain = configuration({10, 40});
    INFO("rod 1's gap to the cluster: " << chain.gap(2));
    CHECK(k_of(chain) == 2);
  }
  SECTION("two rods in the gas beside the commuter give k = 3, however close they are") {
    CHECK(k_of(configuration({10, 40, 60})) == 3);
    CHECK(k_of(configuration({10, 58.5, 60})) == 3);  // rods 1 and 2 touching
  }
  SECTION("one rod at the cluster's edge, within the threshold, with the commuter away, is k = 1") {
    // Rod 1's free gap to rod 2: 96 - 87.5 - 0.5 = 8 < 9.5.
    const auto chain = configuration({10, 87.5});
    INFO("rod 1's gap to the cluster: " << chain.gap(2));
    CHECK(chain.gap(2) == approx(8.0));
    CHECK(k_of(chain) == 1);
  }
  SECTION("the commuter alone, however far from the cluster, is k = 1") {
    CHECK(k_of(configuration({1})) == 1);
    CHECK(k_of(configuration({60})) == 1);
  }
  SECTION("a gap just above the threshold separates, just below does not") {
    // Rod 1 at centre x has the gap 96 - x - 0.5 to rod 2; the threshold is 9.5 (x1 = 95).
    CHECK(k_of(configuration({10, 86 - 1e-9})) == 2);
    CHECK(k_of(configuration({10, 86 + 1e-9})) == 1);
  }
  SECTION("the cluster's rightmost rod counts its gap to the right wall") {
    // All rods but the last packed left of x = 60, the last far from the wall: all in the gas.
    engine::Chain chain({kN, kL, kD, 0.99, 1.0}, 1);
    chain.init_state({10, 50.5, 51.5, 52.5, 53.5, 54.5}, std::vector<double>(kN, 0.0));
    CHECK(k_of(chain) == kN);
  }
}

TEST_CASE("A rod that touches the cluster for less than the hold stays counted",
          "[observers][gas]") {
  G count(kN, kL, kD, 1.0);
  // Rod 1 separated for 4 samples, at the cluster for kHoldSamples - 1, separated again for 4,
  // then at the cluster for good.
  std::vector<int> series;
  for (int j = 0; j < 4; ++j) series.push_back(1);
  for (int j = 0; j < G::kHoldSamples - 1; ++j) series.push_back(0);
  for (int j = 0; j < 4; ++j) series.push_back(1);
  for (int j = 0; j < 3 * G::kHoldSamples; ++j) series.push_back(0);
  std::vector<int> k;
  for (int s : series) {
    count.add_sample(s);
    k.push_back(count.k());
  }
  CAPTURE(series, k);
  // k = 2 from the first sample to kHoldSamples - 1 samples after the last separated one.
  const int last_separated = 4 + (G::kHoldSamples - 1) + 4 - 1;  // 0-based
  for (int j = 0; j < static_cast<int>(k.size()); ++j)
    CHECK(k[j] == (j <= last_separated + G::kHoldSamples - 1 ? 2 : 1));
  const auto r = count.record(count.samples() * G::kSample * kL);  // t0 = L here
  REQUIRE(r.episodes.size() == 1);
  const auto& e = r.episodes.front();
  CHECK(e.start == 0);
  CHECK(e.duration == (last_separated + G::kHoldSamples) * G::kSample);
  CHECK(e.k_max == 2);
  REQUIRE(e.time_at_k.size() == 1);
  CHECK(e.time_at_k[0] == e.duration);
  CHECK(r.time_at_k[G::bin(2)] == e.duration);
  CHECK(r.time_at_k[G::bin(1)] == r.time - e.duration);
}

TEST_CASE("Returns to k = 1 shorter than kMerge are one episode, longer ones two",
          "[observers][gas]") {
  G count(kN, kL, kD, 1.0);
  const int half = static_cast<int>(G::kMerge / G::kSample) / 2;
  auto stay = [&](int samples) {
    for (int j = 0; j < samples; ++j) count.add_sample(1);
  };
  auto away = [&](int samples) {
    for (int j = 0; j < samples; ++j) count.add_sample(0);
  };
  stay(10), away(half), stay(10), away(kApart), stay(10), away(kApart);
  const auto r = count.record(count.samples() * G::kSample * kL);
  REQUIRE(r.episodes.size() == 2);
  // The first spans both stays and the return between them; each ends kHold after its last
  // separated sample, where k fell to 1.
  CHECK(r.episodes[0].start == 0);
  CHECK(r.episodes[0].duration == (10 + half + 10) * G::kSample + G::kHold - G::kSample);
  CHECK(sum(r.episodes[0].time_at_k) == 2 * (10 * G::kSample + G::kHold - G::kSample));
  CHECK(r.episodes[1].duration == 10 * G::kSample + G::kHold - G::kSample);
}

TEST_CASE("The times at each k add up to the averaged time, and an episode's to its duration",
          "[observers][gas]") {
  G count(kN, kL, kD, 1.0);
  // A burst to k = 5 stepping down 5 -> 4 -> 3 -> 2 -> 1, a short episode, and one still open,
  // each after a return to k = 1 longer than kMerge.
  std::vector<int> series(7, 0);
  for (int top = 4; top >= 1; --top)
    for (int j = 0; j < 2 * G::kHoldSamples; ++j) series.push_back(top);
  for (int j = 0; j < kApart; ++j) series.push_back(0);
  series.push_back(2);
  for (int j = 0; j < kApart; ++j) series.push_back(0);
  for (int j = 0; j < 5; ++j) series.push_back(1);
  for (int s : series) count.add_sample(s);
  // The run ended 0.3 t0 after the last sample (t0 = L = 100 time units).
  const double averaged = (count.samples() * G::kSample + 0.3) * kL;
  const auto r = count.record(averaged);
  CAPTURE(series);
  CHECK(r.time == approx(averaged / kL));
  CHECK(sum(r.time_at_k) == approx(r.time));
  REQUIRE(r.episodes.size() == 3);
  CHECK(r.episodes[0].k_max == 5);
  CHECK(r.episodes[0].start == 7 * G::kSample);
  CHECK(r.episodes[1].k_max == 3);
  CHECK(std::isnan(r.episodes[2].duration));
  double at_k2_or_more = 0;
  for (const auto& e : r.episodes) {
    CAPTURE(e.start, e.duration, e.k_max, e.time_at_k);
    CHECK(static_cast<int>(e.time_at_k.size()) == e.k_max - 1);
    if (!std::isnan(e.duration)) CHECK(sum(e.time_at_k) == e.duration);
    at_k2_or_more += sum(e.time_at_k);
  }
  CHECK(at_k2_or_more == approx(r.time - r.time_at_k[G::bin(1)]));
  // Each level of the burst is seen for 2 kHoldSamples samples (2 kHold). The first, k = 5, is
  // held for kHoldSamples - 1 samples more; each later level starts that much later, so it
  // keeps its own length, and k = 2 is held as long after its last sighting.
  CHECK(r.episodes[0].time_at_k[G::bin(5) - 1] == 3 * G::kHold - G::kSample);
  for (int k = 2; k <= 4; ++k) CHECK(r.episodes[0].time_at_k[G::bin(k) - 1] == 2 * G::kHold);
  CHECK(r.episodes[0].duration == 9 * G::kHold - G::kSample);
  // The open episode's time includes the 0.3 t0 after the last sample.
  CHECK(r.episodes[2].time_at_k[0] == approx(5 * G::kSample + 0.3));
}

TEST_CASE("k beyond kMaxK shares one bin, and episodes beyond the list are counted",
          "[observers][gas]") {
  const int N = 100;
  G count(N, 1000, 1, 1.0);
  count.add_sample(G::kMaxK + 3);
  CHECK(count.k() == G::kMaxK + 4);
  for (int j = 0; j < kApart; ++j) count.add_sample(0);
  // kMaxEpisodes + 5 more episodes of one sample each.
  for (int e = 0; e < G::kMaxEpisodes + 5; ++e) {
    count.add_sample(1);
    for (int j = 0; j < kApart; ++j) count.add_sample(0);
  }
  const auto r = count.record(count.samples() * G::kSample * 1000);
  CHECK(r.time_at_k[G::kMaxK] == G::kHold);  // the overflow bin
  CHECK(r.episodes.size() == static_cast<std::size_t>(G::kMaxEpisodes));
  CHECK(r.episodes_dropped == 6);
  CHECK(r.episodes.front().k_max == G::kMaxK + 4);
  CHECK(r.episodes.front().time_at_k.size() == static_cast<std::size_t>(G::kMaxK));
  CHECK(r.episodes.front().time_at_k.back() == G::kHold);
  CHECK(sum(r.time_at_k) == approx(r.time));
}

TEST_CASE("A gas count saved and loaded mid-episode continues to the same bits",
          "[observers][gas][checkpoint]") {
  G a(kN, kL, kD, 1.0);
  for (int s : {0, 0, 2, 2, 1, 0}) a.add_sample(s);
  StateWriter w;
  a.save(w);
  G b(kN, kL, kD, 1.0);
  StateReader in(w.bytes());
  b.load(in);
  CHECK(in.at_end());
  for (auto* c : {&a, &b})
    for (int j = 0; j < 3 * G::kHoldSamples; ++j) c->add_sample(j < 5 ? 3 : 0);
  const double averaged = (a.samples() * G::kSample + 0.1) * kL;
  const auto ra = a.record(averaged), rb = b.record(averaged);
  CHECK(rb.time_at_k == ra.time_at_k);
  REQUIRE(rb.episodes.size() == ra.episodes.size());
  for (std::size_t i = 0; i < ra.episodes.size(); ++i) {
    CHECK(rb.episodes[i].start == ra.episodes[i].start);
    CHECK(rb.episodes[i].duration == ra.episodes[i].duration);
    CHECK(rb.episodes[i].time_at_k == ra.episodes[i].time_at_k);
  }
  SECTION("a count of another N is refused") {
    G one(1, kL, kD, 1.0);
    StateReader again(w.bytes());
    CHECK_THROWS_AS(one.load(again), CorruptState);
  }
}

TEST_CASE("At N = 187, e = 0.9999 the commuter is alone in the gas over a short run",
          "[observers][gas][physics]") {
  runs::MdConfig c;
  c.system = {187, 1000.0, 1.0, 0.9999, 1.0};
  c.transient = 1000 * c.system.t0();
  c.duration = 2000 * c.system.t0();
  c.seed = 3;
  c.bin = 10;
  const auto r = runs::run_md(c);
  const auto gas = r.recorder.gas.record(r.recorder.profile.averaged_time());
  CAPTURE(gas.time, gas.time_at_k, gas.episodes.size());
  CHECK(r.recorder.gas.samples() == static_cast<std::int64_t>(2000 / G::kSample));
  CHECK(gas.time == approx(2000.0));
  CHECK(sum(gas.time_at_k) == approx(gas.time));
  CHECK(gas.time_at_k[G::bin(1)] == approx(gas.time));
  CHECK(gas.episodes.empty());
}
