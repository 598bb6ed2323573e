// A figure-data check on a quantity whose error is not established says "not converged" instead
// of passing or failing.
#include "analysis/checks.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "analysis/claims.h"
#include "analysis/tolerances.h"
#include "approx.h"
#include "cli.h"
#include "common/output.h"
#include "runs/ensemble.h"
#include "runs/result_json.h"
#include "runs/small_run.h"

using namespace knudsen;

namespace {
// A short md result of N = 20 rods with `replicas` replicas, written as DIR/STEM.json.
void write_run(const std::string& dir, const std::string& stem, int replicas) {
  const runs::EnsembleConfig e = test::small_run(replicas, 2, 100, 5);
  nlohmann::json j;
  j["meta"]["params"] = {{"N", 20},    {"L", 1000.0},         {"d", 1.0}, {"e", 0.99}, {"T0", 1.0},
                         {"bin", 1.0}, {"replicas", replicas}};
  runs::write_results(j, runs::run_ensemble(e).records, e.md.system, 1.0);
  std::ofstream(dir + "/" + stem + ".json") << dump_json(j);
}
}  // namespace

TEST_CASE("A check on a quantity that is not converged is neither passed nor failed",
          "[analysis]") {
  const std::string dir = test::scratch("checks_test");
  REQUIRE(system(("mkdir -p " + dir).c_str()) == 0);
  write_run(dir, "one", 1);
  const nlohmann::json plan = {
      {"checks",
       {{{"figure", "t"}, {"kind", "dilute-centre-density"}, {"md", "one"}},
        {{"figure", "t"}, {"kind", "dilute-temperature"}, {"md", "one"}},
        {{"figure", "t"}, {"kind", "mass"}, {"md", "one"}}}}};
  const auto results = analysis::run_plan(plan, {dir, ""});
  REQUIRE(results.size() == 3);
  // One replica: no scatter to compare with, so the window quantities are not converged.
  for (int i : {0, 1}) {
    CAPTURE(analysis::describe(results[i]));
    CHECK_FALSE(results[i].converged);
    CHECK(analysis::describe(results[i]).rfind("NOT CONVERGED", 0) == 0);
    CHECK(results[i].why.find("one replica") != std::string::npos);
  }
  // The mass has no statistical error: it is judged as before.
  CHECK(results[2].converged);
  CHECK(results[2].passed);
  REQUIRE(system(("rm -rf " + dir).c_str()) == 0);
}

TEST_CASE("A scene's transient passes, fails or is not settled by its measured relaxation",
          "[analysis]") {
  const std::string dir = test::scratch("checks_transient_test");
  REQUIRE(system(("mkdir -p " + dir).c_str()) == 0);
  write_run(dir, "scene", 2);
  // A transient of 300 t0 against relaxations that ask for 200 t0, for 500 t0, and one that did
  // not relax within its own run.
  nlohmann::json j = nlohmann::json::parse(std::ifstream(dir + "/scene.json"));
  j["meta"]["params"]["transient"] = 300.0;
  j["meta"]["params"]["init"] = "cluster";
  std::ofstream(dir + "/scene.json") << dump_json(j);
  const nlohmann::json plan = {
      {"checks", {{{"figure", "t"}, {"kind", "transient"}, {"md", "scene"}}}}};
  auto with_needed = [&](const nlohmann::json& needed) {
    std::ofstream(dir + "/scene-relaxation-cluster.json")
        << dump_json({{"transient_needed_t0", needed}, {"slowest", "spread_S"}});
    const auto r = analysis::run_plan(plan, {dir, ""});
    REQUIRE(r.size() == 1);
    return r.front();
  };
  const auto shorter = with_needed(200.0), longer = with_needed(500.0),
             unknown = with_needed(nullptr);
  CAPTURE(analysis::describe(shorter), analysis::describe(longer), analysis::describe(unknown));
  CHECK((shorter.passed && shorter.converged));
  CHECK((!longer.passed && longer.converged));
  CHECK_FALSE(unknown.converged);
  CHECK(unknown.why.find("not resolved") != std::string::npos);
}

TEST_CASE("A missing data file fails its checks, or in a partial release leaves them unpublished",
          "[analysis]") {
  const std::string dir = test::scratch("checks_missing_test");
  REQUIRE(system(("mkdir -p " + dir).c_str()) == 0);
  write_run(dir, "one", 2);
  const nlohmann::json plan = {{"checks",
                                {{{"figure", "t"}, {"kind", "mass"}, {"md", "one"}},
                                 {{"figure", "t"}, {"kind", "mass"}, {"md", "absent"}}}}};
  SECTION("by default the missing run's check fails") {
    const auto results = analysis::run_plan(plan, {dir, ""});
    REQUIRE(results.size() == 2);
    CHECK(results[0].passed);
    CAPTURE(analysis::describe(results[1]));
    CHECK(results[1].published);
    CHECK(results[1].converged);
    CHECK_FALSE(results[1].passed);
  }
  SECTION("with missing files allowed it is unpublished, and the present one still judged") {
    const auto results = analysis::run_plan(plan, {dir, "", true});
    REQUIRE(results.size() == 2);
    CHECK(results[0].passed);
    CHECK(results[0].published);
    CAPTURE(analysis::describe(results[1]));
    CHECK_FALSE(results[1].published);
    CHECK(analysis::describe(results[1]).rfind("NOT PUBLISHED t: mass [md result", 0) == 0);
  }
  SECTION("a file that exists but is damaged fails even so") {
    std::ofstream(dir + "/absent.json") << "{ not json";
    const auto results = analysis::run_plan(plan, {dir, "", true});
    REQUIRE(results.size() == 2);
    CHECK(results[1].published);
    CHECK_FALSE(results[1].passed);
    REQUIRE(system(("rm -f " + dir + "/absent.json").c_str()) == 0);
  }
  REQUIRE(system(("rm -rf " + dir).c_str()) == 0);
}

TEST_CASE("A check and the claim on the same quantity never disagree", "[analysis][claims]") {
  const std::string dir = test::scratch("checks_claims_test");
  REQUIRE(system(("mkdir -p " + dir).c_str()) == 0);
  write_run(dir, "scene", 2);
  const std::string path = dir + "/scene.json";
  nlohmann::json j = nlohmann::json::parse(std::ifstream(path));
  const analysis::System s{20, 1000.0, 1.0, 0.99, 1.0};
  const analysis::Band band = analysis::footnote27_band(s);
  // The plateau inside footnote 27's band, a little outside it (within three errors), and far
  // outside it, with a converged error: the check passes exactly when the claim does not
  // disagree.
  for (const double v : {0.5 * (band.lo + band.hi), band.hi + 0.002, band.hi + 0.05}) {
    j["meta"]["observables"]["plateau_T"] = {{"value", v}, {"error", 0.001}, {"converged", true}};
    std::ofstream(path) << dump_json(j);
    const auto check = analysis::run_check(
        {{"figure", "t"}, {"kind", "dilute-temperature"}, {"md", "scene"}}, {dir, ""});
    const auto m = analysis::load_md(path);
    const analysis::Claim claim =
        analysis::plateau_claim(m, "scene", analysis::observed_plateau_T(m));
    const analysis::Verdict verdict = analysis::verdict(claim);
    CAPTURE(v, band.lo, band.hi, analysis::describe(check.at(0)), analysis::verdict_name(verdict));
    CHECK(check.at(0).converged);
    CHECK(check.at(0).passed == (verdict != analysis::Verdict::Disagrees));
  }
  REQUIRE(system(("rm -rf " + dir).c_str()) == 0);
}
