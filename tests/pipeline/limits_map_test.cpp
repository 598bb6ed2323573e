// The boundaries of a map, located from its points and both of their starts.
#include "pipeline/limits_map.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "../approx.h"

using namespace knudsen::pipeline;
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
          "[pipeline][limits]") {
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
  CHECK(b[0]["fluidization"].is_null());
  CHECK(b[0]["starts_disagree"].empty());
}

TEST_CASE("Fluidization is bracketed from both starts", "[pipeline][limits]") {
  // The homogeneous start stays fluid up to 1e-2, where the packed one is not: epsilon_crit lies
  // above 1e-2 / N, and at or below the next point, where both are clustered.
  const nlohmann::json points = {point(187, 1e-4, 0.0, "fluidized", 0.0, "fluidized"),
                                 point(187, 1e-3, 1.0, "one commuter", 0.0, "fluidized"),
                                 point(187, 1e-2, 1.0, "one commuter", 0.0, "fluidized"),
                                 point(187, 1e-1, 0.95, "one commuter", 0.96, "one commuter"),
                                 point(567, 1e-2, 0.8, "one commuter", 0.8, "one commuter")};
  const auto b = map_boundaries(points);
  REQUIRE(b.size() == 2);
  REQUIRE(b[0]["N"] == 187);
  const auto& f = b[0]["fluidization"];
  CAPTURE(f.dump());
  CHECK(f["N_epsilon_fluid"] == 1e-2);
  CHECK(f["N_epsilon_clustered"] == 1e-1);
  CHECK(f["epsilon_clustered"].get<double>() == approx(1e-1 / 187));
  CHECK(b[0]["starts_disagree"] == nlohmann::json({1e-3, 1e-2}));
  CHECK(b[1]["fluidization"].is_null());
  CHECK(b[1]["half_one_commuter"].empty());
}
