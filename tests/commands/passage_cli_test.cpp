// knudsen passage on real runs from the homogeneous start: a finished run and one still going
// (its --partial result), each read as md wrote them, and what is left of each.
#include <filesystem>
#include <string>

#include "approx.h"
#include "cli.h"

using namespace knudsen::test;

TEST_CASE("passage reads a finished run and a running one as md wrote them",
          "[cli][first-passage]") {
  const std::string dir = scratch("passage");
  std::filesystem::create_directories(dir);
  // N = 20, e = 0.99 clusters within 2e4 t0 from the homogeneous start: with after-clustering
  // the run ends; with a budget too short to cluster it is only a partial result.
  const std::string common =
      " --N 20 --e 0.99 --init homogeneous --duration 1000 --replicas 2 --bin 10 --quiet";
  REQUIRE(run_cli("md" + common + " --max-duration 256000 --after-clustering 30000 --out " + dir +
                  "/done.json")
              .status == 0);
  REQUIRE(run_cli("md" + common + " --max-duration 4000 --partial " + dir +
                  "/going-partial.json --out " + scratch("going-final.json"))
              .status == 0);
  const auto r = run_cli("passage --dir " + dir + " --scenes done,going,absent --out " +
                         scratch("passage.json") + " --numbers " + scratch("passage.tex"));
  CAPTURE(r.err);
  REQUIRE(r.status == 0);
  const auto t = read_json(scratch("passage.json")).at("scenes");
  REQUIRE(t.size() == 3);
  const auto md = read_json(dir + "/done.json").at("meta").at("state");
  SECTION("the finished run: its clustering times as md found them, and nothing left") {
    CHECK(t[0].at("finished").get<bool>());
    CHECK(t[0].at("clustering") == md.at("clustering"));
    CHECK(t[0].at("clustering").at("seen") == 2);
    CHECK(t[0].at("plan").at("left_t0").get<double>() == 0);
  }
  SECTION("the running one: its rounds so far, censored, with the rest of its budget left") {
    CHECK_FALSE(t[1].at("finished").get<bool>());
    const double seen = t[1].at("observed_t0").at("longest").get<double>();
    CHECK(seen < 4000);
    CHECK(t[1].at("plan").at("left_t0").get<double>() == approx(2 * (4000 - seen)));
  }
  SECTION("a scene with nothing yet is listed as not started") {
    CHECK_FALSE(t[2].at("started").get<bool>());
    CHECK_FALSE(t[2].contains("clustering"));
  }
  std::filesystem::remove_all(dir);
}
