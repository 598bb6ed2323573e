// The boundaries of a map, located from its points.
#include "pipeline/limits_map.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "../approx.h"

using namespace knudsen::pipeline;
using knudsen::test::approx;

namespace {
nlohmann::json point(long long N, double ne, double k1, const std::string& state) {
  return {{"N", N},
          {"N_epsilon", ne},
          {"epsilon", ne / N},
          {"state", state},
          {"models_against", "cluster"},
          {"starts", {{"cluster", {{"gas", {{"k1", {{"value", k1}}}}}}}}}};
}
}  // namespace

TEST_CASE("The one-commuter fraction's half is interpolated in log N epsilon",
          "[pipeline][limits]") {
  const nlohmann::json points = {point(20, 0.01, 0.9, "one commuter"),
                                 point(20, 1, 0.3, "several commuters"),
                                 point(20, 0.1, 0.7, "one commuter")};
  const auto b = map_boundaries(points);
  REQUIRE(b.size() == 1);
  REQUIRE(b[0]["half_one_commuter"].size() == 1);
  const auto& c = b[0]["half_one_commuter"][0];
  // Between 0.1 (0.7) and 1 (0.3): half way in log, sqrt(0.1).
  CHECK(c["N_epsilon"].get<double>() == approx(std::sqrt(0.1), 1e-12));
  CHECK(c["lo"] == 0.1);
  CHECK(c["hi"] == 1);
  CHECK(c["falling"] == true);
  CHECK(b[0]["fluidization"].is_null());
}

TEST_CASE("Fluidization is bracketed by the last fluid point and the next", "[pipeline][limits]") {
  const nlohmann::json points = {point(187, 1e-4, 0.0, "fluidized"),
                                 point(187, 1e-3, 0.0, "fluidized"),
                                 point(187, 1e-2, 0.8, "one commuter"),
                                 point(567, 1e-2, 0.8, "one commuter")};
  const auto b = map_boundaries(points);
  REQUIRE(b.size() == 2);
  REQUIRE(b[0]["N"] == 187);
  CHECK(b[0]["fluidization"]["N_epsilon_lo"] == 1e-3);
  CHECK(b[0]["fluidization"]["N_epsilon_hi"] == 1e-2);
  CHECK(b[0]["fluidization"]["epsilon_hi"].get<double>() == approx(1e-2 / 187));
  // The k = 1 fraction rises through one half there.
  REQUIRE(b[0]["half_one_commuter"].size() == 1);
  CHECK(b[0]["half_one_commuter"][0]["falling"] == false);
  CHECK(b[1]["fluidization"].is_null());
  CHECK(b[1]["half_one_commuter"].empty());
}
