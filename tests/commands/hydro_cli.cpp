// The hydro and hybrid commands from the outside: outputs, and bad input refused with exit
// status 2, one line naming the parameter, and no file written.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "analysis/checks.h"
#include "approx.h"
#include "cli.h"

using knudsen::test::approx;
using knudsen::test::file_exists;
using knudsen::test::read_json;
using knudsen::test::scratch;
using Run = knudsen::test::CliRun;

namespace {

Run run(const std::string& args) {
  return knudsen::test::run_cli(args);
}

const std::string kOut = scratch("hydro_cli_out.json");
const std::string kSynthetic =
    std::string(KNUDSEN_SOURCE_DIR) + "/tests/models/data/md_synthetic.json";

}  // namespace

TEST_CASE("hydro writes the solution scalars and a profile of the requested length",
          "[cli][hydro]") {
  for (const std::string method : {"exact", "shooting"}) {
    std::remove(kOut.c_str());
    const Run r = run("hydro --C 10 --points 50 --method " + method + " --out " + kOut);
    INFO(method << ": " << r.err);
    REQUIRE(r.status == 0);
    const auto j = read_json(kOut);
    for (const char* k :
         {"n0", "Phi0", "p", "T_L", "C", "x1", "steps", "function_evaluations", "cpu_seconds"})
      CHECK(j["meta"].contains(k));
    CHECK(j["meta"]["params"]["N"] == 187);
    for (const char* k : {"x", "n", "T", "Phi", "kappa"}) CHECK(j["profile"][k].size() == 50);
    CHECK(j["meta"]["p"].get<double>() == approx(0.01945176561414207, 1e-9));
  }
  std::remove(kOut.c_str());
}

TEST_CASE("hydro --fit reads an md profile and records the fit", "[cli][hydro]") {
  std::remove(kOut.c_str());
  const Run r =
      run("hydro --N 50 --L 200 --e 0.999 --fit " + kSynthetic + " --points 20 --out " + kOut);
  INFO(r.err);
  REQUIRE(r.status == 0);
  const auto j = read_json(kOut);
  CHECK(j["meta"]["fit"]["C"].get<double>() == approx(20.0, 0.02));
  CHECK(j["meta"]["C"] == j["meta"]["fit"]["C"]);
  // A profile without replica records has no jackknife error, and its C is not converged.
  CHECK(j["meta"]["fit"]["C_err"].is_null());
  CHECK(j["meta"]["fit"]["converged"] == false);
  CHECK(j["meta"]["fit"]["not_converged_because"].get<std::string>().find("no replica records") !=
        std::string::npos);
  std::remove(kOut.c_str());
}

TEST_CASE("A fit of C that runs to its bound is reported, and the checks on it fail",
          "[cli][hydro][check]") {
  // The synthetic profile made as sharp as a packed cluster: one commuter's density before the
  // cluster, close packing in it; no C of the model (and none in its bracket) makes that.
  auto md = read_json(kSynthetic);
  auto& n = md["profile"]["n"];
  const auto& x = md["profile"]["x"];
  for (size_t i = 0; i < n.size(); ++i) n[i] = x[i].get<double>() < 150 ? 1.0 / 150 : 1.0;
  const std::string sharp = scratch("sharp.json"), fitted = scratch("fitted.json"),
                    other = scratch("other.json");
  std::ofstream(sharp) << md.dump();
  const Run r = run("hydro --N 50 --L 200 --e 0.999 --fit " + sharp +
                    " --fit-weights uniform --points 200 --out " + fitted);
  INFO(r.err);
  REQUIRE(r.status == 0);
  SECTION("hydro says so on stderr and in meta.fit") {
    CHECK(r.err.find("ran to the bound C = 1e+06") != std::string::npos);
    const auto j = read_json(fitted);
    CHECK(j["meta"]["fit"]["at_bound"] == true);
    CHECK(j["meta"]["fit"]["C_bracket"] == nlohmann::json::array({1e-4, 1e6}));
  }
  SECTION("the hydro widening check on it fails with that reason, not with a number") {
    REQUIRE(run("hydro --N 50 --L 200 --e 0.9995 --C 10 --points 200 --out " + other).status == 0);
    const nlohmann::json plan_json = {{"checks",
                                       {{{"figure", "t"},
                                         {"kind", "hydro-widening"},
                                         {"models",
                                          {std::filesystem::path(other).stem().string(),
                                           std::filesystem::path(fitted).stem().string()}}}}}};
    const auto results = knudsen::analysis::run_plan(
        plan_json, {std::filesystem::path(fitted).parent_path().string(), ""});
    REQUIRE(results.size() == 1);
    INFO(knudsen::analysis::describe(results[0]));
    CHECK_FALSE(results[0].passed);
    CHECK(results[0].converged);
    CHECK(results[0].relation.find("ran to its bound C = 1e+06") != std::string::npos);
  }
  for (const auto& f : {sharp, fitted, other}) std::remove(f.c_str());
}

TEST_CASE("hybrid writes the step profile of Eqs. (16)-(17)", "[cli][hybrid]") {
  std::remove(kOut.c_str());
  const Run r = run("hybrid --N 567 --plateau footnote --points 30 --out " + kOut);
  INFO(r.err);
  REQUIRE(r.status == 0);
  const auto j = read_json(kOut);
  CHECK(j["meta"]["x1"].get<double>() == approx(434.0));
  CHECK(j["meta"]["T_plateau"].get<double>() == approx(std::pow(1 - 0.5e-4, 2 * 566), 1e-12));
  CHECK(j["profile"]["x"].size() == 30);
  std::remove(kOut.c_str());
}

TEST_CASE("Bad input exits with status 2, names the parameter and writes nothing",
          "[cli][hydro][hybrid]") {
  struct Bad {
    std::string args, name;
  };
  const Bad cases[] = {
      {"hydro --out " + kOut, "C"},
      {"hydro --C 1 --fit " + kSynthetic + " --out " + kOut, "C"},
      {"hydro --C -1 --out " + kOut, "C"},
      {"hydro --C 1 --N 1000 --out " + kOut, "N"},
      {"hydro --C 1 --N 0 --out " + kOut, "N"},
      {"hydro --C 1 --e 1.5 --out " + kOut, "e"},
      {"hydro --C 1 --L -3 --out " + kOut, "L"},
      {"hydro --C 1 --rtol 0 --out " + kOut, "rtol"},
      {"hydro --C 1 --points 1 --out " + kOut, "points"},
      {"hydro --C 1 --model vdW --out " + kOut, "model"},
      {"hydro --C 1 --method euler --out " + kOut, "method"},
      {"hydro --fit /nonexistent.json --out " + kOut, "fit"},
      {"hydro --C 1 --out /nonexistent/dir/out.json", "--out"},
      {"hydro --C 1 --Cee 3 --out " + kOut, "Cee"},
      {"hybrid --N 1001 --out " + kOut, "N"},
      {"hybrid --plateau leading --N 999 --e 0.99 --out " + kOut, "plateau"},
      {"hybrid --plateau hot --out " + kOut, "plateau"},
  };
  for (const auto& c : cases) {
    std::remove(kOut.c_str());
    const Run r = run(c.args);
    INFO(c.args << "\n-> " << r.err);
    CHECK(r.status == 2);
    CHECK(r.err.find(c.name) != std::string::npos);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK_FALSE(file_exists(kOut));
  }
}

TEST_CASE("One scene file with md keys drives hydro and hybrid", "[cli][hydro][hybrid]") {
  const std::string scene = scratch("hydro_cli_scene.json");
  std::ofstream(scene)
      << R"({"N": 20, "L": 1000, "e": 0.9999, "T0": 1, "init": "cluster", "seed": 7,
                             "duration": 10, "bin": 5, "C": 100, "plateau": "leading"})";
  for (const std::string cmd : {"hydro", "hybrid"}) {
    std::remove(kOut.c_str());
    const Run r = run(cmd + " --scene " + scene + " --points 10 --out " + kOut);
    INFO(cmd << ": " << r.err);
    CHECK(r.status == 0);
    CHECK(file_exists(kOut));
  }
  std::remove(scene.c_str());
  std::remove(kOut.c_str());
}
