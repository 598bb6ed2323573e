// The md and merge commands from the outside: bad input is refused with exit status 2, one line
// that names the parameter, and no output file.
#include <nlohmann/json.hpp>

#include "approx.h"
#include "cli.h"

using namespace knudsen::test;

namespace {
const std::string kMdOut = scratch("md_cli_out.json");
const std::string kBad = scratch("md_cli_bad.json"), kA = scratch("md_cli_a.json"),
                  kB = scratch("md_cli_b.json");

void expect_refused(const std::string& args, const std::string& named) {
  std::remove(kMdOut.c_str());
  const CliRun r = run_cli("md " + args + " --out " + kMdOut + " --quiet");
  INFO("knudsen md " << args << "\n  -> status " << r.status << ", stderr: " << r.err);
  CHECK(r.status == 2);
  CHECK(r.err.find(named) != std::string::npos);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  CHECK_FALSE(file_exists(kMdOut));
}
}  // namespace

TEST_CASE("md refuses bad input with one line naming the parameter", "[cli][md]") {
  expect_refused("--N 0 --duration 1", "N");
  expect_refused("--N 2.5 --duration 1", "N");
  expect_refused("--d -1 --duration 1", "d");
  expect_refused("--N 1000 --L 1000 --duration 1", "L");
  expect_refused("--e 0 --duration 1", "e");
  expect_refused("--e 1.5 --duration 1", "e");
  expect_refused("--e nan --duration 1", "e");
  expect_refused("--T0 0 --duration 1", "T0");
  expect_refused("--duration 0", "duration");
  expect_refused("", "duration");
  expect_refused("--duration 1 --bin 0", "bin");
  expect_refused("--duration 1 --init hot", "init");
  expect_refused("--duration 1 --bogus 3", "--bogus");
  expect_refused("--duration 1 --replicas 0", "replicas");
  expect_refused("--duration 1 --replicas 4 --replicas-at-most 0", "replicas-at-most");
  expect_refused("--duration 1 --target-error 0.01", "max-duration");
  expect_refused("--duration 1 --target-error 0.01 --max-duration 10", "replicas");
  expect_refused(
      "--duration 1 --target-error 0.01 --max-duration 10 --replicas 4 --replicas-at-most 1",
      "replicas");
  expect_refused("--scene /nonexistent/scene.json", "/nonexistent/scene.json");
  expect_refused("--scene " + write_temp(kBad, "{\"N\": 20, \"duraton\": 5}"), "duraton");
  expect_refused("--scene " + write_temp(kBad, "{\"N\": 20, "), "not valid JSON");
  expect_refused("--scene " + write_temp(kBad, "[1, 2]"), "JSON object");
  std::remove(kBad.c_str());
}

TEST_CASE("md takes a scene file, with flags overriding it", "[cli][md]") {
  const std::string scene = write_temp(scratch("md_cli_scene.json"),
                                       "{\"N\": 5, \"L\": 50, \"e\": 0.9, \"duration\": 2}");
  const CliRun r = run_cli("md --scene " + scene + " --e 0.8 --out " + kMdOut + " --quiet");
  REQUIRE(r.status == 0);
  std::ifstream in(kMdOut);
  const auto j = nlohmann::json::parse(in);
  CHECK(j["meta"]["params"]["N"] == 5);
  CHECK(j["meta"]["params"]["e"] == 0.8);
  CHECK(j["meta"]["params"]["bin"] == 1.0);  // derived from d, and recorded
  CHECK(j["profile"]["n"].size() == 50);
  std::remove(kMdOut.c_str());
  std::remove(scene.c_str());
}

TEST_CASE("A cut to fewer replicas keeps the total averaging time in longer ones", "[cli][md]") {
  const std::string base = "md --N 20 --L 200 --e 0.99 --transient 20 --seed 4 --quiet ";
  SECTION("4 replicas of 200 t0 at most 2 are 2 replicas of 400 t0, bit for bit") {
    REQUIRE(run_cli(base +
                    "--replicas 4 --duration 400 --duration-scale 0.5 --replicas-at-most 2 "
                    "--out " +
                    kA)
                .status == 0);
    REQUIRE(run_cli(base + "--replicas 2 --duration 400 --out " + kB).status == 0);
    const auto a = read_json(kA), b = read_json(kB);
    CHECK(a["meta"]["replica_count"] == 2);
    CHECK(a["meta"]["averaged_time_per_replica_t0"].get<double>() == approx(400.0));
    CHECK(a["meta"]["averaged_time_t0"].get<double>() == approx(4 * 200.0));
    CHECK(a["profile"] == b["profile"]);
    CHECK(a["meta"]["params"]["replicas-at-most"] == 2);
  }
  SECTION("md-plan says the cut md makes, without running it") {
    const std::string plan = scratch("md_cli_plan.txt");
    REQUIRE(std::system((std::string(KNUDSEN_BINARY) +
                         " md-plan --N 20 --L 200 --replicas 4 --duration 400 --duration-scale 0.5 "
                         "--replicas-at-most 2 > " +
                         plan)
                            .c_str()) == 0);
    std::ifstream in(plan);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    CHECK(text == "replicas 2\nduration 400\n");
    std::remove(plan.c_str());
  }
  SECTION("a run with no more replicas than the bound is left as it is") {
    REQUIRE(run_cli(base + "--replicas 2 --duration 400 --replicas-at-most 4 --out " + kA).status ==
            0);
    REQUIRE(run_cli(base + "--replicas 2 --duration 400 --out " + kB).status == 0);
    CHECK(read_json(kA)["profile"] == read_json(kB)["profile"]);
  }
  std::remove(kA.c_str());
  std::remove(kB.c_str());
}

TEST_CASE("merge refuses shards of different runs and repeated replicas", "[cli][merge]") {
  REQUIRE(run_cli("md --N 5 --L 50 --duration 2 --out " + kA + " --quiet").status == 0);
  REQUIRE(run_cli("md --N 5 --L 50 --duration 2 --e 0.5 --out " + kB + " --quiet").status == 0);
  CliRun r = run_cli("merge " + kA + " " + kB + " --out " + kMdOut);
  INFO(r.err);
  CHECK(r.status == 2);
  CHECK(r.err.find("other parameters") != std::string::npos);
  r = run_cli("merge " + kA + " " + kA + " --out " + kMdOut);
  CHECK(r.status == 2);
  CHECK(r.err.find("more than one input") != std::string::npos);
  CHECK_FALSE(file_exists(kMdOut));
  std::remove(kA.c_str());
  std::remove(kB.c_str());
}

TEST_CASE("md refuses snapshot times outside the run or not numbers", "[cli][md][snapshots]") {
  expect_refused("--N 5 --L 50 --duration 2 --snapshot-at 0,abc", "snapshot-at");
  expect_refused("--N 5 --L 50 --duration 2 --snapshot-at 3", "snapshot-at");
  expect_refused("--N 5 --L 50 --duration 2 --snapshot-at -1", "snapshot-at");
  expect_refused("--N 5 --L 50 --duration 2 --snapshot-at 1,,2", "snapshot-at");
}
