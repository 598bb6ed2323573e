// The gas counts of several replicas together: times summed, episodes listed with their replica.
#include "runs/gas_statistics.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "approx.h"
#include "runs/result_json.h"
#include "runs/synthetic_records.h"

using namespace knudsen;
using knudsen::test::approx;
using G = observers::GasCount;

namespace {

// A replica of `time` t0 that spent `at_two` of them with two rods in the gas, in `episodes`
// equal episodes (the last one open when `open`).
runs::ReplicaRecord replica(int index, double time, double at_two, int episodes, bool open) {
  runs::ReplicaRecord r;
  r.index = index;
  r.gas.time = time;
  r.gas.time_at_k.assign(G::kMaxK + 1, 0.0);
  r.gas.time_at_k[G::bin(1)] = time - at_two;
  r.gas.time_at_k[G::bin(2)] = at_two;
  for (int e = 0; e < episodes; ++e) {
    const double length = at_two / episodes;
    const bool last_open = open && e + 1 == episodes;
    r.gas.episodes.push_back({100.0 * (e + 1), last_open ? NAN : length, 2, {length}});
  }
  return r;
}

}  // namespace

TEST_CASE("The gas statistics of replicas add their times and keep each episode's replica",
          "[runs][gas]") {
  const std::vector<runs::ReplicaRecord> records = {replica(0, 1000, 300, 3, false),
                                                    replica(3, 3000, 0, 0, false),
                                                    replica(5, 2000, 500, 1, true)};
  const auto s = runs::gas_statistics(records);
  CHECK(s.replicas == 3);
  CHECK(s.time == 6000);
  CHECK(s.time_at_k[G::bin(2)] == 800);
  CHECK(s.fraction[G::bin(1)] == approx(5200.0 / 6000));
  CHECK(s.fraction[G::bin(2)] == approx(800.0 / 6000));
  double total = 0;
  for (double f : s.fraction) total += f;
  CHECK(total == approx(1.0));
  REQUIRE(s.episodes.size() == 4);
  CHECK(s.episodes[0].replica == 0);
  CHECK(s.episodes[3].replica == 5);
  CHECK(s.open == 1);
  CHECK(s.longest == approx(100.0));
  CHECK(s.episodes_per_replica == std::vector<std::uint64_t>{3, 0, 1});
  CHECK(s.replica_index == std::vector<int>{0, 3, 5});
}

TEST_CASE("A replica's gas count survives its JSON record, and records without one are skipped",
          "[runs][gas]") {
  auto r = replica(2, 1000, 250, 2, true);
  r.gas.episodes_dropped = 4;
  const auto back =
      runs::record_from_json(nlohmann::json::parse(runs::record_to_json(r).dump()), "test", 1.0);
  CHECK(back.gas.time == r.gas.time);
  CHECK(back.gas.time_at_k == r.gas.time_at_k);
  CHECK(back.gas.episodes_dropped == 4);
  REQUIRE(back.gas.episodes.size() == 2);
  CHECK(back.gas.episodes[0].duration == r.gas.episodes[0].duration);
  CHECK(std::isnan(back.gas.episodes[1].duration));
  CHECK(back.gas.episodes[1].time_at_k == r.gas.episodes[1].time_at_k);

  runs::ReplicaRecord old;  // a result of a build before the gas was counted
  const auto s = runs::gas_statistics({old, r});
  CHECK(s.replicas == 1);
  CHECK(s.time == 1000);
  CHECK(s.episodes_per_replica == std::vector<std::uint64_t>{6});
}

namespace {

// A replica of `time` t0 whose episodes start at `starts` and last `durations` (NaN: open), each
// with its largest k and all of its time at that k.
runs::ReplicaRecord episodes(int index, double time, const std::vector<double>& starts,
                             const std::vector<double>& durations, const std::vector<int>& k_max) {
  runs::ReplicaRecord r;
  r.index = index;
  r.gas.time = time;
  r.gas.time_at_k.assign(G::kMaxK + 1, 0.0);
  double high = 0;
  for (std::size_t e = 0; e < starts.size(); ++e) {
    const double length = std::isnan(durations[e]) ? time - starts[e] : durations[e];
    std::vector<double> at(static_cast<std::size_t>(k_max[e] - 1), 0.0);
    at.back() = length;
    r.gas.time_at_k[G::bin(k_max[e])] += length;
    high += length;
    r.gas.episodes.push_back({starts[e], durations[e], k_max[e], at});
  }
  r.gas.time_at_k[G::bin(1)] = time - high;
  return r;
}

}  // namespace

TEST_CASE(
    "The episodes' lifetimes, gaps and largest k have the survival functions they were built "
    "with",
    "[runs][gas]") {
  // Replica 0: episodes [1e3, 3e3), [2e4, 6e4), [8e4, 8.1e4); replica 1: [5e3, 2.5e4), then one
  // open from 5e4 to its end at 1e5.
  const std::vector<runs::ReplicaRecord> records = {
      episodes(0, 1e5, {1e3, 2e4, 8e4}, {2e3, 4e4, 1e3}, {2, 3, 2}),
      episodes(1, 1e5, {5e3, 5e4}, {2e4, NAN}, {5, 2})};
  const auto s = runs::gas_statistics(records);
  const auto d = runs::gas_episode_distributions(s);
  CHECK(d.closed == 4);
  // Durations 1e3, 2e3, 2e4, 4e4: P(D >= x) = 1, 3/4, 1/2, 1/4.
  CHECK(d.duration.x == std::vector<double>{1e3, 2e3, 2e4, 4e4});
  CHECK(d.duration.p == std::vector<double>{1.0, 0.75, 0.5, 0.25});
  CHECK(d.mean_duration == approx(63e3 / 4));
  const double m = 63e3 / 4;
  const double var =
      (std::pow(1e3 - m, 2) + std::pow(2e3 - m, 2) + std::pow(2e4 - m, 2) + std::pow(4e4 - m, 2)) /
      4;
  CHECK(d.cv == approx(std::sqrt(var) / m));
  // Those lasting at least kMerge = 1e4: 2e4 and 4e4, remaining 1e4 and 3e4 beyond it.
  CHECK(d.residual_at_merge == approx(2e4));
  // Gaps: replica 0 from 3e3 to 2e4 and from 6e4 to 8e4; replica 1 from 2.5e4 to 5e4. The
  // stretch between replica 0's last and replica 1's first is no gap.
  CHECK(d.gaps == 3);
  CHECK(d.gap.x == std::vector<double>{17e3, 2e4, 25e3});
  CHECK(d.gap.p[1] == approx(2.0 / 3));
  CHECK(d.mean_gap == approx(62e3 / 3));
  // Largest k: 2 (three episodes, the open one included), 3 (one), 4 (none), 5 (one).
  CHECK(d.k_max_value == std::vector<int>{2, 3, 4, 5});
  CHECK(d.k_max_count == std::vector<int>{3, 1, 0, 1});
  // Time at k >= 2: 2e3 + 4e4 + 1e3 in replica 0, 2e4 + 5e4 in replica 1, of 2e5 in all; the
  // open 5e4 and the 4e4 hold more than half of the 1.13e5.
  CHECK(d.carriers == 2);
  const auto h = runs::high_fraction(s);
  CHECK(h.value == approx(113e3 / 2e5));
  REQUIRE(s.high_fraction_per_replica.size() == 2);
  CHECK(s.high_fraction_per_replica[0] == approx(0.43));
  CHECK(s.high_fraction_per_replica[1] == approx(0.7));
  // The replicas' scatter: standard deviation of 0.43 and 0.7 over sqrt(2).
  CHECK(h.error == approx(0.135, 1e-12));
}

TEST_CASE("Memoryless episodes have a residual life equal to their mean and a cv near one",
          "[runs][gas]") {
  // Durations at the quantiles of an exponential of mean 3e4 t0: -mean ln(1 - (i + 1/2) / n).
  const double mean = 3e4;
  const int n = 4000;
  std::vector<double> starts, durations;
  std::vector<int> k;
  double t = 0;
  for (int i = 0; i < n; ++i) {
    const double x = -mean * std::log(1 - (i + 0.5) / n);
    starts.push_back(t);
    durations.push_back(x);
    k.push_back(2);
    t += x + 2 * G::kMerge;
  }
  const auto d = runs::gas_episode_distributions(
      runs::gas_statistics({episodes(0, t + G::kMerge, starts, durations, k)}));
  CHECK(d.mean_duration == approx(mean, 2e-3));
  CHECK(d.cv == approx(1.0, 2e-2));
  CHECK(d.residual_at_merge == approx(mean, 2e-2));
  // Every gap is 2 kMerge.
  CHECK(d.gaps == n - 1);
  CHECK(d.gap.x.front() == approx(2 * G::kMerge, 1e-9));
  CHECK(d.gap.x.back() == approx(2 * G::kMerge, 1e-9));
}

TEST_CASE("The episodes' distributions are in t0 whatever the time unit", "[runs][gas]") {
  // The same sample sequence of the gas count in two unit systems (t0 = L sqrt(m / T0) = 1000
  // and 250 time units): the records, and so the distributions, must be the same in t0.
  observers::GasCount a(20, 1000, 1, 1), b(20, 500, 0.5, 4);
  REQUIRE(a.interval() == approx(500));
  REQUIRE(b.interval() == approx(125));
  auto feed = [](observers::GasCount& g) {
    // Rod 1 out for 100 samples, then 3e4 samples of the commuter alone, then rods 1 and 2 out for
    // 400 samples, then the commuter alone to the end.
    for (int i = 0; i < 200; ++i) g.add_sample(0);
    for (int i = 0; i < 100; ++i) g.add_sample(1);
    for (int i = 0; i < 30000; ++i) g.add_sample(0);
    for (int i = 0; i < 400; ++i) g.add_sample(2);
    for (int i = 0; i < 30000; ++i) g.add_sample(0);
  };
  feed(a);
  feed(b);
  runs::ReplicaRecord ra, rb;
  ra.gas = a.record(a.samples() * a.interval());
  rb.gas = b.record(b.samples() * b.interval());
  const auto da = runs::gas_episode_distributions(runs::gas_statistics({ra}));
  const auto db = runs::gas_episode_distributions(runs::gas_statistics({rb}));
  CHECK(ra.gas.time == approx(rb.gas.time));
  REQUIRE(da.closed == 2);
  CHECK(db.duration.x == da.duration.x);
  CHECK(db.gap.x == da.gap.x);
  CHECK(db.k_max_count == da.k_max_count);
  // In t0: 100 (then 400) samples of 0.5 t0 with rods out, held for a further kHold - kSample
  // (the hold counts the last sample itself).
  CHECK(da.duration.x.front() == approx(50 + G::kHold - G::kSample));
  CHECK(da.duration.x.back() == approx(200 + G::kHold - G::kSample));
  // The second starts at sample 30301, (30300 x 0.5) t0, the first ended at 159.5 t0.
  CHECK(da.gap.x == std::vector<double>{15150 - 159.5});
  CHECK(da.k_max_value == std::vector<int>{2, 3});
}

TEST_CASE("The one-commuter state is measured on the batches no episode overlaps", "[runs][gas]") {
  // 8 replicas of 100 batches (t0 = 1000 time units, batches of 1): the window holds 1 in every
  // batch but batches 50..59, where an episode of 0.009 t0 from 0.0502 t0 puts three times as much.
  const engine::System sys{10, 1000.0, 1.0, 0.9, 1.0};
  std::mt19937_64 rng(12);
  std::normal_distribution<double> noise(0.0, 0.01);
  const auto clean = test::synthetic_records(8, 100, [&](int) { return 1.0 + noise(rng); });
  auto records = clean;
  for (auto& r : records) {
    r.gas.episodes.push_back({0.0502, 0.009, 2, {0.009}});
    for (int b = 50; b < 60; ++b) r.series.window_time[b] *= 3;
  }
  const runs::OneCommuter one = runs::one_commuter(records, sys, 1.0);
  // The clean records' value over the same kept batches, and over all of them.
  runs::BatchMasks keep(8, std::vector<char>(100, 1));
  for (auto& k : keep) std::fill(k.begin() + 50, k.begin() + 60, 0);
  const auto kept = runs::replica_values(clean, sys, 1.0, "dilute_n", keep);
  const auto all = runs::replica_values(records, sys, 1.0, "dilute_n", 100, 0);
  CAPTURE(one.n.value, kept[0].value, all[0].value);
  CHECK(one.time == approx(0.9));
  REQUIRE(one.n_replicas.size() == 8);
  for (int i = 0; i < 8; ++i) CHECK(one.n_replicas[i] == approx(kept[i].value));
  CHECK(all[0].value > 1.15 * one.n_replicas[0]);  // the episode's batches raise the mean by 20 %
  CHECK(runs::gas_effect(records, sys.t0()).density == approx(3.0, 0.01));
}
