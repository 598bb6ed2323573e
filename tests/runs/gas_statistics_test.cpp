// The gas counts of several replicas together: times summed, episodes listed with their replica.
#include "runs/gas_statistics.h"

#include <cmath>

#include "approx.h"
#include "runs/md_output.h"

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

TEST_CASE("A replica's gas count survives its JSON record; records without one are skipped",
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
