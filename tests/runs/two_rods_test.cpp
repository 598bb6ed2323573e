// One collision of two rods run by the engine (Fig. 2): the worldlines obey the paper's rule.
#include "runs/two_rods.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <tuple>

#include "analysis/checks.h"
#include "approx.h"
#include "cli.h"
#include "common/error.h"
#include "common/json_file.h"

using namespace knudsen;
using knudsen::test::approx;

TEST_CASE("The worldlines of one collision conserve momentum and scale the relative velocity by e",
          "[runs][collision][physics]") {
  // Velocities read off positions a time step apart carry round-off of ulp(x) / dt.
  constexpr double kSlope = 1e-10;
  for (auto [e, v1, v2] : {std::tuple{0.9, 1.0, -0.4}, std::tuple{0.5, 2.0, 1.5},
                           std::tuple{1.0, 0.3, -0.7}, std::tuple{0.01, -0.2, -3.0}}) {
    CAPTURE(e, v1, v2);
    const runs::Worldlines w = runs::two_rod_collision({e, v1, v2, 1.0, 201});
    const runs::MeasuredCollision m = runs::measure_collision(w);
    CHECK(m.v1 == approx(v1, kSlope, kSlope));
    CHECK(m.v2 == approx(v2, kSlope, kSlope));
    CHECK(m.v1_after + m.v2_after == approx(v1 + v2, kSlope, kSlope));
    CHECK(m.v2_after - m.v1_after == approx(-e * (v2 - v1), kSlope, kSlope));
    // The energy lost is the fraction 1 - e^2 of the relative motion's, (1 - e^2) u^2 / 4.
    const double lost =
        0.5 * (v1 * v1 + v2 * v2 - m.v1_after * m.v1_after - m.v2_after * m.v2_after);
    CHECK(lost == approx(0.25 * (1 - e * e) * (v1 - v2) * (v1 - v2), kSlope, kSlope));
    CHECK(m.closest == approx(1.0, 1e-12, 1e-12));
  }
}

TEST_CASE("Elastic rods of equal mass exchange their velocities", "[runs][collision][physics]") {
  const runs::MeasuredCollision m =
      runs::measure_collision(runs::two_rod_collision({1.0, 1.25, -0.5, 2.0, 101}));
  CHECK(m.v1_after == approx(-0.5, 1e-10, 1e-10));
  CHECK(m.v2_after == approx(1.25, 1e-10, 1e-10));
  CHECK(m.closest == approx(2.0, 1e-12, 1e-12));  // d = 2
}

TEST_CASE("Rods that do not approach, or an e not in 0 < e <= 1, are refused",
          "[runs][collision]") {
  CHECK_THROWS_WITH(runs::two_rod_collision({0.9, -0.4, 1.0, 1.0, 101}),
                    Catch::Contains("parameter v2"));
  CHECK_THROWS_WITH(runs::two_rod_collision({1.5, 1.0, -0.4, 1.0, 101}),
                    Catch::Contains("parameter e"));
  CHECK_THROWS_WITH(runs::two_rod_collision({0.9, 1.0, -0.4, 1.0, 3}),
                    Catch::Contains("parameter samples"));
}

TEST_CASE("The figure-data check of Fig. 2 fails worldlines that break the rule",
          "[runs][collision]") {
  const runs::Worldlines w = runs::two_rod_collision({0.9, 1.0, -0.4, 1.0, 101});
  auto check = [&](const runs::Worldlines& lines, double e) {
    nlohmann::json j = runs::worldlines_to_json(lines);
    j["meta"]["params"] = {{"e", e}, {"d", 1.0}};
    const std::string dir = test::scratch("collision_check");
    REQUIRE(std::system(("mkdir -p " + dir).c_str()) == 0);
    std::ofstream(dir + "/worldlines.json") << j.dump();
    const auto r = analysis::run_check(
        {{"figure", "fig2"}, {"kind", "collision-rule"}, {"collision", "worldlines"}}, {dir, ""});
    std::remove((dir + "/worldlines.json").c_str());
    REQUIRE(r.size() == 3);
    for (const auto& c : r) INFO(analysis::describe(c));
    return r;
  };
  for (const auto& c : check(w, 0.9)) CHECK(c.passed);
  // The same lines read as e = 0.8: restitution fails, momentum still holds.
  const auto wrong_e = check(w, 0.8);
  CHECK(wrong_e[0].passed);
  CHECK_FALSE(wrong_e[1].passed);
  // Rod 2 leaving a little faster than the rule allows: momentum fails.
  runs::Worldlines faster = w;
  const std::size_t n = faster.t.size();
  faster.x2[n - 1] += 1e-6 * (faster.t[n - 1] - faster.t[n - 2]);
  CHECK_FALSE(check(faster, 0.9)[0].passed);
  // Rods that overlap at the contact.
  runs::Worldlines overlap = w;
  overlap.x2[n / 2] -= 0.01;
  CHECK_FALSE(check(overlap, 0.9)[2].passed);
}
