// The scene-driven commands (md, hydro, hybrid) as one family: one validation of the system, one
// declaration of every scene key, and one compatibility rule for shards.
#include "commands/scene_specs.h"

#include <string>

#include "approx.h"
#include "cli.h"

using namespace knudsen::test;

namespace {

const std::string kSpecsOut = scratch("scene_specs_out.json");

// What a command says about bad input, without the "knudsen CMD: error: " that names it.
std::string cli_refusal(const std::string& command, const std::string& args) {
  std::remove(kSpecsOut.c_str());
  const CliRun r = run_cli(command + " " + args + " --out " + kSpecsOut);
  INFO("knudsen " << command << " " << args << "\n  -> status " << r.status << ": " << r.err);
  CHECK(r.status == 2);
  CHECK_FALSE(file_exists(kSpecsOut));
  const std::string prefix = "knudsen " + command + ": error: ";
  REQUIRE(r.err.rfind(prefix, 0) == 0);
  return r.err.substr(prefix.size());
}

// The flags each command needs besides the system.
const std::pair<std::string, std::string> kCommands[] = {
    {"md", "--duration 1 --quiet"}, {"hydro", "--C 10"}, {"hybrid", ""}};

}  // namespace

TEST_CASE("Every command refuses the same bad system with the same message", "[cli][params]") {
  for (const std::string bad : {"--N 0", "--N 1000000000000", "--d -1", "--L -3", "--N 100 --L 50",
                                "--e 0", "--e 1.5", "--e nan", "--T0 0", "--T0 -1"}) {
    const std::string md = cli_refusal("md", bad + " --duration 1 --quiet");
    for (const auto& [cmd, flags] : kCommands) {
      INFO(cmd << " " << bad);
      CHECK(cli_refusal(cmd, bad + " " + flags) == md);
    }
  }
}

TEST_CASE("A scene key with a wrong value is refused by every command that reads the scene",
          "[cli][params]") {
  const std::string scene = scratch("scene_specs_scene.json");
  for (const std::string key :
       {"\"init\": \"hot\"", "\"model\": \"vdW\"", "\"method\": \"euler\"",
        "\"observable\": \"dilute-T\"", "\"plateau\": \"hot\"", "\"fit-weights\": \"none\"",
        "\"seed\": 1.5", "\"points\": \"many\"", "\"C\": \"large\""}) {
    write_temp(scene, "{\"duration\": 1, \"C\": 10, " + key + "}");
    std::string first;
    for (const auto& [cmd, flags] : kCommands) {
      INFO(cmd << " with " << key);
      const std::string said = cli_refusal(cmd, "--scene " + scene + " " + flags);
      if (first.empty()) first = said;
      CHECK(said == first);
    }
  }
  std::remove(scene.c_str());
}

TEST_CASE("A scene key declared by several commands has one kind and one set of choices",
          "[params]") {
  const auto commands = knudsen::commands::scene_commands();
  for (const auto& a : commands)
    for (const auto& b : commands)
      for (const auto& s : a.specs)
        for (const auto& t : b.specs)
          if (s.name == t.name && s.scene_key && t.scene_key) {
            INFO(s.name << " in " << a.command << " and " << b.command);
            CHECK(s.kind == t.kind);
            CHECK(s.choices == t.choices);
          }
}

TEST_CASE("merge accepts shards that differ only in run control and refuses other physics",
          "[cli][merge]") {
  const std::string a = scratch("shard_a.json"), b = scratch("shard_b.json"),
                    c = scratch("shard_c.json"), all = scratch("shard_all.json"),
                    ckpt = scratch("shard_a.ckpt"), csv = scratch("shard_b.csv");
  const std::string run = "md --N 5 --L 50 --e 0.9 --duration 20 --seed 3 --quiet ";
  REQUIRE(run_cli(run + "--replicas 1 --checkpoint " + ckpt + " --checkpoint-every 0 --out " + a)
              .status == 0);
  REQUIRE(run_cli(run + "--replicas 2 --first-replica 1 --threads 2 --csv " + csv + " --out " + b)
              .status == 0);
  REQUIRE(run_cli(run + "--replicas 3 --out " + all).status == 0);
  SECTION("shards of one run merge into the run of all their replicas") {
    const CliRun r = run_cli("merge " + a + " " + b + " --out " + kSpecsOut);
    INFO(r.err);
    REQUIRE(r.status == 0);
    CHECK(read_json(kSpecsOut)["profile"] == read_json(all)["profile"]);
  }
  SECTION("a shard of other physics is refused") {
    REQUIRE(run_cli("md --N 5 --L 50 --e 0.8 --duration 20 --seed 3 --quiet --first-replica 1 "
                    "--out " +
                    c)
                .status == 0);
    std::remove(kSpecsOut.c_str());
    const CliRun r = run_cli("merge " + a + " " + c + " --out " + kSpecsOut);
    CHECK(r.status == 2);
    CHECK(r.err.find("other parameters") != std::string::npos);
    CHECK_FALSE(file_exists(kSpecsOut));
  }
  for (const auto& f : {a, b, c, all, ckpt, csv, kSpecsOut}) std::remove(f.c_str());
}
