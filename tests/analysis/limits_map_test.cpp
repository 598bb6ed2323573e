// The map of a sweep: a start's state, the boundaries located from its points and both of
// their starts, and its tally.
#include "analysis/limits_map.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <utility>

#include "../approx.h"

using namespace knudsen::analysis;
using knudsen::test::approx;

namespace {
nlohmann::json start(double share, const std::string& state) {
  return {{"one_commuter_share", share}, {"state", state}};
}
// A point whose packed start gives (share, state) and whose homogeneous start gives (share_h,
// state_h).
nlohmann::json point(long long N, double ne, double share, const std::string& state, double share_h,
                     const std::string& state_h) {
  return {{"N", N},
          {"N_epsilon", ne},
          {"agree", state == state_h},
          {"starts", {{"cluster", start(share, state)}, {"homogeneous", start(share_h, state_h)}}}};
}
}  // namespace

TEST_CASE("The one-commuter share's half is interpolated in log N epsilon, start by start",
          "[analysis][limits]") {
  const nlohmann::json points = {point(20, 0.01, 0.9, "one commuter", 0.9, "one commuter"),
                                 point(20, 1, 0.3, "several commuters", 0.3, "several commuters"),
                                 point(20, 0.1, 0.7, "one commuter", 0.7, "one commuter")};
  const auto b = map_boundaries(points);
  REQUIRE(b.size() == 1);
  REQUIRE(b[0]["half_one_commuter"].size() == 2);
  for (const auto& c : b[0]["half_one_commuter"]) {
    CAPTURE(c.dump());
    // Between 0.1 (0.7) and 1 (0.3): half way in log, sqrt(0.1).
    CHECK(c["N_epsilon"].get<double>() == approx(std::sqrt(0.1), 1e-12));
    CHECK(c["lo"] == 0.1);
    CHECK(c["hi"] == 1);
    CHECK(c["falling"] == true);
  }
  CHECK(b[0]["coexisting"].empty());
  CHECK(b[0]["undetermined"].empty());
}

TEST_CASE("A start's state is read from its dilute window and its gas count",
          "[analysis][limits][state]") {
  SECTION("a dense homogeneous gas with no wide gap is fluidized, however long k = 1 holds") {
    // The published homogeneous start of N = 567, N epsilon = 0.1: n = 0.36 in the window, 156
    // times one rod over the free length, and k = 1 all the time.
    CHECK(state_of(155.0, 1.0, 567) == "fluidized");
  }
  SECTION("the limit is 2 slack (N - 1) excess rods") {
    const double limit = 2 * knudsen::observers::ClusterState::kSlack * 186;
    CHECK(state_of(limit * (1 + 1e-9), 1.0, 187) == "fluidized");
    CHECK(state_of(limit * (1 - 1e-9), 1.0, 187) == "one commuter");
  }
  SECTION("hot rods beside a packed cluster are several commuters, the packed picture one") {
    // N = 187, e = 0.9999 from the homogeneous start: 6.7 times one rod in the window, k = 1
    // for 0.3% of the time; the release's packed start: one rod, k = 1 for 99.6%.
    CHECK(state_of(5.7, 0.003, 187) == "several commuters");
    CHECK(state_of(0.0, 0.996, 187) == "one commuter");
  }
}

TEST_CASE("The map's tally counts the points by their verdict's state", "[analysis][limits]") {
  nlohmann::json ok = point(20, 0.1, 0.9, "one commuter", 0.9, "one commuter");
  ok["state"] = "one commuter";
  ok["verdict"] = "one steady state";
  ok["agree"] = true;
  ok["source"] = "release";
  ok["starts"]["cluster"]["stopped_by"] = "max-duration";
  ok["starts"]["cluster"]["averaged_time_per_replica_t0"] = 2e4;
  ok["starts"]["homogeneous"]["stopped_by"] = "clustered";
  ok["starts"]["homogeneous"]["averaged_time_per_replica_t0"] = 5e3;
  ok["starts"]["homogeneous"]["cpu_seconds_with_pilot_and_relaxation"] = 7.0;
  nlohmann::json half = point(567, 3, 0.3, "one commuter", 0.3, "one commuter");
  half["state"] = "collapse";
  half["agree"] = false;
  half["starts"]["cluster"] = {{"failed", "knudsen md: error: inelastic collapse at t = 1"}};
  nlohmann::json both = point(187, 0.01, 1, "one commuter", 0, "fluidized");
  both["state"] = "coexisting";
  const nlohmann::json map = {{"points", {ok, half, both}}, {"left_out", {"N2-Ne10"}}};
  const MapTally t = map_tally(map);
  CHECK(t.points == 3);
  CHECK(t.one_start == 1);
  CHECK(t.collapse == 1);
  CHECK(t.one_commuter == 1);
  CHECK(t.coexisting == 1);
  CHECK(t.undecided == 1);
  CHECK(t.several == 0);
  CHECK(t.from_release == 1);
  CHECK(t.agree == 1);
  CHECK(t.by_target == 1);
  CHECK(t.by_cap == 0);
  CHECK(t.cpu_seconds == 7.0);
  CHECK(t.max_duration == std::make_pair(2e4, 2e4));
  REQUIRE(t.averaging_by_N.count(20) == 1);
  CHECK(t.averaging_by_N.at(20) == std::make_pair(5e3, 2e4));
  CHECK(t.left_out == 1);
}
