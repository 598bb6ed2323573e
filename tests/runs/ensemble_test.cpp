#include "runs/ensemble.h"

#include <cmath>

#include "approx.h"
#include "runs/result_json.h"
#include "runs/small_run.h"

using namespace knudsen;
using knudsen::test::small_run;

namespace {
nlohmann::json results(const std::vector<runs::ReplicaRecord>& records) {
  nlohmann::json j;
  runs::write_results(j, records, small_run(1, 1).md.system, 1.0);
  return j;
}
}  // namespace

TEST_CASE("Replicas give the same result on any number of threads", "[runs]") {
  const auto one = runs::run_ensemble(small_run(4, 1));
  const auto two = runs::run_ensemble(small_run(4, 2));
  CHECK(results(one.records)["profile"] == results(two.records)["profile"]);
  CHECK(results(one.records)["trace"] == results(two.records)["trace"]);
  CHECK(results(one.records)["meta"]["gas"] == results(two.records)["meta"]["gas"]);
}

TEST_CASE("Shards merged from their JSON records equal one run of all replicas", "[runs]") {
  const auto all = runs::run_ensemble(small_run(4, 2));
  auto first = small_run(2, 1), second = small_run(2, 1);
  second.first_replica = 2;
  std::vector<runs::ReplicaRecord> merged;
  for (const auto* part : {&second, &first})
    for (const auto& r : runs::run_ensemble(*part).records)
      merged.push_back(runs::record_from_json(nlohmann::json::parse(runs::record_to_json(r).dump()),
                                              "test", 1.0));
  std::sort(merged.begin(), merged.end(),
            [](const auto& a, const auto& b) { return a.index < b.index; });
  CHECK(results(merged)["profile"] == results(all.records)["profile"]);
  CHECK(results(merged)["meta"]["gas"] == results(all.records)["meta"]["gas"]);
  CHECK(results(merged)["meta"]["gas"]["replicas"] == 4);
}

TEST_CASE("Four replicas halve the error of one", "[runs][physics]") {
  // The dilute density's error from blocking, one replica against four.
  const auto one = results(runs::run_ensemble(small_run(1, 2)).records);
  const auto four = results(runs::run_ensemble(small_run(4, 2)).records);
  double e1 = 0, e4 = 0;
  for (int k = 0; k < 400; ++k) {
    e1 += four["profile"]["n_err"][k].get<double>() == 0 ? 0
                                                         : one["profile"]["n_err"][k].get<double>();
    e4 += four["profile"]["n_err"][k].get<double>();
  }
  CAPTURE(e1, e4);
  CHECK(e4 / e1 == Approx(0.5).epsilon(0.3));
}

TEST_CASE("A target error stops the run once the estimate is converged and small enough",
          "[runs]") {
  // At e = 0.999: at e = 0.99 this small cluster's expansions make its replicas scatter beyond
  // what blocking allows for as long as 1e5 t0, and the honest error never settles.
  auto e = small_run(2, 2);
  e.md.system.e = 0.999;
  e.target_error = 0.01;
  e.observable = "dilute-n";
  e.max_duration = 1e5 * e.md.system.t0();
  const auto res = runs::run_ensemble(e);
  INFO(res.stop_reason << ": error " << res.target.error << " after " << res.rounds << " rounds ("
                       << res.target.reason << ")");
  CHECK(res.stop_reason == "target error reached");
  CHECK(res.target.error <= 0.01);
  CHECK(res.target.converged);
  CHECK(res.target.value == Approx(1.0 / (1000 - 19)).epsilon(0.05));
  SECTION("and the error it stopped at is the output's summary of the dilute density") {
    nlohmann::json j;
    runs::write_results(j, res.records, e.md.system, 1.0);
    const auto& s = j["meta"]["observables"]["dilute_n"];
    CAPTURE(s.dump());
    CHECK(res.target.value == Approx(s["value"].get<double>()).epsilon(1e-12));
    CHECK(res.target.error * res.target.value == Approx(s["error"].get<double>()).epsilon(1e-12));
    CHECK(s["error"].get<double>() >= s["error_blocking"].get<double>());
    CHECK(s["error"].get<double>() >= s["error_replicas"].get<double>());
  }
  SECTION("and an unreachable target stops at max-duration, saying so") {
    e.target_error = 1e-9;
    e.max_duration = 800 * e.md.system.t0();
    const auto capped = runs::run_ensemble(e);
    CHECK(capped.stop_reason.rfind("max-duration reached", 0) == 0);
    CHECK(capped.averaged_time == Approx(800 * e.md.system.t0()));
  }
}

TEST_CASE("A collision cap ends the rounds before the one that would pass it", "[runs]") {
  auto e = small_run(2, 2);
  e.md.system.e = 0.999;
  e.max_duration = 64 * e.md.duration;
  const auto full = runs::run_ensemble(e);
  CHECK(full.stop_reason == "max-duration reached");
  CHECK(full.averaged_time == Approx(e.max_duration));
  double collisions = 0;
  for (const auto& r : full.records) collisions += static_cast<double>(r.collisions_total);
  SECTION("a cap below the whole run stops it at a shorter length, saying so") {
    e.max_collisions = collisions / 3;
    const auto capped = runs::run_ensemble(e);
    double used = 0;
    for (const auto& r : capped.records) used += static_cast<double>(r.collisions_total);
    INFO(capped.stop_reason << " after " << capped.rounds << " rounds, " << used << " of cap "
                            << e.max_collisions);
    CHECK(capped.stop_reason == "collision cap reached");
    CHECK(capped.averaged_time < full.averaged_time);
    CHECK(used <= e.max_collisions);
    CHECK(capped.rounds < full.rounds);
  }
  SECTION("a cap above it changes nothing") {
    e.max_collisions = 2 * collisions;
    const auto same = runs::run_ensemble(e);
    CHECK(same.stop_reason == "max-duration reached");
    CHECK(same.rounds == full.rounds);
  }
}

TEST_CASE("The output counts the collisions the TC model made elastic", "[runs]") {
  // N = 187, e = 0.9 collapses without the TC model; with it a share of collisions is elastic.
  runs::EnsembleConfig e;
  e.md.system = {187, 1000.0, 1.0, 0.9, 1.0};
  e.md.init = "homogeneous";
  e.md.duration = 20 * e.md.system.t0();
  e.md.tc = 1e-6 * e.md.system.t0();
  e.md.bin = 1.0;
  const auto res = runs::run_ensemble(e);
  const auto& r = res.records.front();
  CAPTURE(r.collisions, r.elastic_by_tc);
  CHECK(r.elastic_by_tc > 0);
  CHECK(r.elastic_by_tc < r.collisions);
  const auto back =
      runs::record_from_json(nlohmann::json::parse(runs::record_to_json(r).dump()), "test", 1.0);
  CHECK(back.elastic_by_tc == r.elastic_by_tc);
  CHECK(results(res.records)["meta"]["collisions_made_elastic_by_tc"] == r.elastic_by_tc);
}
