// The map's verdict by first-passage times (analysis/limits_map.h, point_verdict) on synthetic
// replica records: each start's passage from its records, the verdict from both, the clustering
// rate's fit and the epsilon_crit bracket by decided points only.
#include <catch2/catch.hpp>
#include <cmath>
#include <utility>
#include <vector>

#include "../approx.h"
#include "analysis/limits_map.h"
#include "observers/cluster_state.h"

using namespace knudsen;
using namespace knudsen::analysis;
using knudsen::test::approx;
using observers::RodState;

namespace {
constexpr double kPersist = observers::ClusterState::kPersist;

// A replica's record: clustered (or censored) at `tc`, escaped (or censored) at `te`, observed
// for `T`, ending in `last`, with a time fraction `k1` at k = 1 in the gas count.
runs::ReplicaRecord record(double T, bool clustered, double tc, bool escaped = false, double te = 0,
                           RodState last = RodState::kOneCommuter, double k1 = 1.0) {
  runs::ReplicaRecord r;
  r.state_recorded = true;
  auto& s = r.state;
  s.time = T;
  s.clustered = clustered;
  s.clustering = tc;
  s.escaped = escaped;
  s.escape = clustered ? te : 0;
  s.last = last;
  if (clustered) s.passages.push_back({tc, true});
  if (escaped) s.passages.push_back({te, false});
  if (!clustered && last != RodState::kOneCommuter) s.passages.push_back({0, false});
  s.time_in[static_cast<int>(last)] = T;
  r.gas.time = T;
  r.gas.time_at_k = {k1 * T, (1 - k1) * T};
  return r;
}
std::vector<runs::ReplicaRecord> four(const runs::ReplicaRecord& r) {
  return {r, r, r, r};
}

// A homogeneous start that stays a dense gas for T: the gas count sees k = 1 all the time (no
// gap wide enough), but the configuration is not packed.
std::vector<runs::ReplicaRecord> dense_gas(double T) {
  return four(record(T, false, T, false, 0, RodState::kDenseFluid, 1.0));
}
// A packed start that stays one commuter for T.
std::vector<runs::ReplicaRecord> packed_lasting(double T) {
  return four(record(T, true, 0, false, T));
}
}  // namespace

TEST_CASE("A start's passage: the median over replicas, or the lower bound it exceeds",
          "[analysis][limits][verdict]") {
  SECTION("homogeneous: three of four replicas cluster, so the median is known") {
    const auto sp = start_passage({record(1e6, true, 2e4), record(1e6, true, 3e4),
                                   record(1e6, true, 5e4), record(1e6, false, 1e6)},
                                  "homogeneous");
    CHECK(sp.replicas == 4);
    CHECK(sp.changed());
    CHECK(sp.passage.median == 3e4);
    CHECK(sp.persistence() == 0);
  }
  SECTION("packed: no replica escapes, so it persists beyond the runs") {
    const auto sp = start_passage(packed_lasting(2e5), "cluster");
    CHECK_FALSE(sp.changed());
    CHECK(sp.persistence() == 2e5);
    // Its own state was there from the start: the relaxation is the confirming windows.
    CHECK(sp.relaxation_t0 == approx(kPersist));
  }
  SECTION("packed: a replica that was never one commuter for good escaped at 0") {
    const auto sp = start_passage(
        four(record(1e5, false, 1e5, false, 0, RodState::kGasBesideCluster, 0.2)), "cluster");
    CHECK(sp.changed());
    CHECK(sp.passage.median == 0);
    CHECK(sp.last_state == "gas_beside_cluster");
  }
  SECTION("packed: a run too short to confirm any state is censored, not an escape") {
    auto r = record(3e3, false, 3e3);
    r.state.passages.clear();
    const auto sp = start_passage(four(r), "cluster");
    CHECK_FALSE(sp.changed());
    CHECK(sp.persistence() == 3e3);
  }
}

TEST_CASE("The point's verdict from both starts", "[analysis][limits][verdict]") {
  SECTION("a dense homogeneous gas is never one commuter, however long k = 1 holds") {
    // The packed start escapes to the gas; the homogeneous start stays a dense gas.
    const auto h = start_passage(dense_gas(5e5), "homogeneous");
    const auto p =
        start_passage(four(record(5e5, true, 0, true, 2e4, RodState::kDenseFluid, 1.0)), "cluster");
    const auto v = point_verdict(h, p);
    CHECK(v.verdict == "one steady state");
    CHECK(v.state == "dense fluid");
    CHECK(v.state != "one commuter");
  }
  SECTION("the homogeneous start clusters and the packed one persists: one steady state") {
    const auto h = start_passage(four(record(3e5, true, 4e4)), "homogeneous");
    const auto v = point_verdict(h, start_passage(packed_lasting(1e6), "cluster"));
    CHECK(v.verdict == "one steady state");
    CHECK(v.state == "one commuter");
    CHECK(v.why.find("4e+04 t0") != std::string::npos);
    CHECK(v.why.find("1e+06 t0") != std::string::npos);
  }
  SECTION("a censored homogeneous start beside a persistent packed one is never one steady state") {
    // Both persist: coexisting once each outlasts kCoexist relaxations of the other, and
    // undetermined where one does not.
    const double relax = kPersist;  // both starts settle at once
    const auto p = start_passage(packed_lasting(kCoexist * relax * 3), "cluster");
    const auto h_long = start_passage(dense_gas(kCoexist * relax * 2), "homogeneous");
    const auto h_short = start_passage(dense_gas(kCoexist * relax / 2), "homogeneous");
    CHECK(h_long.relaxation_t0 == approx(relax));
    const auto coexist = point_verdict(h_long, p);
    CHECK(coexist.verdict == "coexisting states");
    CHECK(coexist.state == "coexisting");
    const auto undetermined = point_verdict(h_short, p);
    CHECK(undetermined.verdict == "undetermined");
    CHECK(undetermined.why.find("less than 10 times") != std::string::npos);
    // The homogeneous start's gas count reads k = 1 throughout: it does not matter.
    CHECK(point_verdict(h_short, p).state != "one commuter");
  }
  SECTION("a persisting start watched for less than the other took to change: undetermined") {
    const auto h = start_passage(four(record(3e5, true, 4e4)), "homogeneous");
    const auto v = point_verdict(h, start_passage(packed_lasting(2e4), "cluster"));
    CHECK(v.verdict == "undetermined");
    CHECK(v.why.find("watched only 2e+04 t0") != std::string::npos);
  }
  SECTION("both starts leave their state: undetermined") {
    const auto h = start_passage(four(record(3e5, true, 4e4)), "homogeneous");
    const auto p =
        start_passage(four(record(3e5, true, 0, true, 5e4, RodState::kDenseFluid)), "cluster");
    CHECK(point_verdict(h, p).verdict == "undetermined");
  }
  SECTION("a start stopped by inelastic collapse makes the point collapse") {
    StartPassage p;
    p.start = "cluster";
    p.collapsed = true;
    const auto v = point_verdict(start_passage(four(record(3e5, true, 4e4)), "homogeneous"), p);
    CHECK(v.verdict == "collapse");
    CHECK(v.why.find("packed start") != std::string::npos);
  }
}

TEST_CASE("The clustering rate's fit finds a known edge", "[analysis][limits][verdict]") {
  // tau_c = 1 / (a (x - x_c)) with a = 2e-4, x_c = 0.05.
  const double a = 2e-4, xc = 0.05;
  std::vector<std::pair<double, double>> pts;
  for (double x : {0.06, 0.08, 0.1, 1.0}) pts.push_back({x, 1 / (a * (x - xc))});
  const auto f = fit_clustering_rate(pts);
  // The three lowest N epsilon are used (kFitPoints); the fourth, far from the edge, is not.
  CHECK(f.points == 3);
  CHECK(f.x_c == approx(xc, 1e-6));
  CHECK(f.a == approx(a, 1e-5));
  SECTION("tau_c ~ 1/(N epsilon) has its edge at zero") {
    const auto g = fit_clustering_rate({{0.001, 1e6}, {0.01, 1e5}, {0.1, 1e4}});
    CHECK(std::abs(g.x_c) < 1e-9);
    CHECK(g.a == approx(1e-3, 1e-5));
  }
  SECTION("with fewer than two resolved points there is no fit") {
    const auto g = fit_clustering_rate({{0.06, 1 / (a * 0.01)}, {1.0, 10.0}});
    CHECK(g.points == 1);
    CHECK(std::isnan(g.x_c));
  }
}

TEST_CASE("epsilon_crit is bracketed by decided points only", "[analysis][limits][verdict]") {
  auto pt = [](double ne, const std::string& verdict, const std::string& state, double tau) {
    nlohmann::json p = {{"N", 20}, {"N_epsilon", ne}, {"verdict", verdict}, {"state", state}};
    p["starts"]["homogeneous"]["one_commuter_share"] = state == "one commuter" ? 1.0 : 0.0;
    if (tau > 0) p["starts"]["homogeneous"]["passage"]["median_t0"] = tau;
    return p;
  };
  const nlohmann::json points = {pt(0.001, "one steady state", "dense fluid", 0),
                                 pt(0.01, "coexisting states", "coexisting", 0),
                                 pt(0.02, "undetermined", "undetermined", 0),
                                 pt(0.05, "one steady state", "one commuter", 1e5),
                                 pt(0.1, "one steady state", "one commuter", 2e4),
                                 pt(0.3, "one steady state", "one commuter", 5e3)};
  const auto b = map_boundaries(points);
  REQUIRE(b.size() == 1);
  const auto& ec = b[0]["epsilon_crit"];
  CAPTURE(ec.dump());
  // The undetermined point at 0.02 does not count: the bracket is (0.01, 0.05].
  CHECK(ec["N_epsilon_not_clustered"] == 0.01);
  CHECK(ec["N_epsilon_clustered"] == 0.05);
  CHECK(ec["not_clustered_verdict"] == "coexisting states");
  CHECK(ec["fit"]["points"] == 3);
  CHECK(b[0]["coexisting"] == nlohmann::json({0.01}));
  CHECK(b[0]["undetermined"] == nlohmann::json({0.02}));
}
