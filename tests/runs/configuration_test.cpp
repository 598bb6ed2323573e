// Configurations written at requested times (md --snapshot-at): the engine's real state, taken
// without disturbing the run.
#include <cmath>
#include <string>

#include "approx.h"
#include "runs/ensemble.h"
#include "runs/replica.h"
#include "runs/result_json.h"

using namespace knudsen;

namespace {

runs::MdConfig config() {
  runs::MdConfig c;
  c.system = {20, 1000.0, 1.0, 0.99, 1.0};
  const double t0 = c.system.t0();
  c.init = "homogeneous";
  c.transient = 30 * t0;
  c.duration = 20 * t0;
  c.seed = 5;
  c.bin = 1.0;
  c.trace_every = c.duration / 512;
  return c;
}

}  // namespace

TEST_CASE("Taking configurations does not change the run", "[runs][snapshots]") {
  runs::MdConfig plain = config(), with = config();
  const double t0 = plain.system.t0();
  with.snapshot_at = {0.0, 12.5 * t0, 30 * t0, 41.25 * t0, 50 * t0};
  const runs::Replica a = runs::run_md(plain), b = runs::run_md(with);
  REQUIRE(a.chain.counters().collisions == b.chain.counters().collisions);
  CHECK(a.chain.counters().hot_wall_hits == b.chain.counters().hot_wall_hits);
  for (int i = 0; i < 20; ++i) CHECK(a.chain.velocity(i) == b.chain.velocity(i));
  for (int k = 0; k < a.recorder.profile.bins(); ++k) {
    CHECK(a.recorder.profile.total(k).time == b.recorder.profile.total(k).time);
    CHECK(a.recorder.profile.total(k).vel2 == b.recorder.profile.total(k).vel2);
  }
  CHECK(a.recorder.trace_x_cm == b.recorder.trace_x_cm);
  REQUIRE(b.configurations.size() == with.snapshot_at.size());
  for (std::size_t k = 0; k < b.configurations.size(); ++k)
    CHECK(b.configurations[k].t == with.snapshot_at[k]);
}

TEST_CASE("A configuration is the state the chain has at that time", "[runs][snapshots]") {
  runs::MdConfig c = config();
  const double t0 = c.system.t0();
  c.snapshot_at = {0.0, 12.5 * t0, 41.25 * t0};
  const runs::Replica r = runs::run_md(c);
  for (const auto& conf : r.configurations) {
    CAPTURE(conf.t / t0);
    // The same seed run separately to that time, with no observer.
    engine::Chain chain(c.system, runs::replica_seed(c.seed, 0));
    chain.init_homogeneous();
    engine::NullObserver none;
    chain.run_until(conf.t, none);
    REQUIRE(conf.x.size() == 20);
    // Positions are kept beside the gaps and brought up to date at the observer's stops, so
    // with the recorder watching they agree to round-off; velocities carry the dynamics exactly.
    for (int i = 0; i < 20; ++i) {
      CHECK(conf.x[i] == knudsen::test::approx(chain.centre(i), 1e-12, 1e-9));
      CHECK(conf.v[i] == chain.velocity(i));
    }
    // Hard rods in order, inside the tube.
    CHECK(conf.x.front() >= 0.5 - 1e-12);
    CHECK(conf.x.back() <= 1000.0 - 0.5 + 1e-12);
    for (int i = 1; i < 20; ++i) {
      INFO("rods " << i - 1 << " and " << i << " at " << conf.x[i - 1] << ", " << conf.x[i]);
      CHECK(conf.x[i] - conf.x[i - 1] >= 1.0 - 1e-9);
    }
  }
}

TEST_CASE("Configurations survive a checkpoint and the JSON of a result", "[runs][snapshots]") {
  runs::MdConfig c = config();
  const double t0 = c.system.t0();
  c.snapshot_at = {0.0, 10 * t0, 45 * t0};
  runs::Replica a(c, 1);
  a.run_transient();  // takes the first two
  REQUIRE(a.configurations.size() == 2);
  StateWriter w;
  a.save(w);
  runs::Replica b(c, 1);
  StateReader in(w.bytes());
  b.load(in);
  CHECK(in.at_end());
  for (runs::Replica* r : {&a, &b}) r->advance_to(c.duration);
  REQUIRE(b.configurations.size() == 3);
  for (std::size_t k = 0; k < 3; ++k) {
    CHECK(a.configurations[k].t == b.configurations[k].t);
    CHECK(a.configurations[k].x == b.configurations[k].x);
    CHECK(a.configurations[k].v == b.configurations[k].v);
  }
  const runs::ReplicaRecord rec = runs::make_record(b);
  const runs::ReplicaRecord back = runs::record_from_json(runs::record_to_json(rec), "test", 1.0);
  REQUIRE(back.configurations.size() == 3);
  CHECK(back.configurations[2].x == rec.configurations[2].x);
  // The result names each configuration's replica and gives its time in t0.
  nlohmann::json j;
  j["meta"] = nlohmann::json::object();
  runs::write_results(j, {rec}, c.system, c.bin);
  REQUIRE(j["snapshots"].size() == 3);
  CHECK(j["snapshots"][2]["replica"] == 1);
  CHECK(j["snapshots"][2]["t"].get<double>() == knudsen::test::approx(45.0));
}
