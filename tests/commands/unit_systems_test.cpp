// One dimensionless system run in two unit systems must give the same numbers everywhere the
// paper's units are used: the fit of C, the checks and the report's numbers. The second system
// halves d and L at the same T0: lengths and times halve (t0 = L sqrt(m / T0)), velocities and
// energies stay, so the engine (whose clock is re-based at fixed fractions of t0) follows the
// same trajectory and every dimensionless number must agree to round-off.
#include <cstdio>
#include <sstream>
#include <string>

#include "analysis/checks.h"
#include "approx.h"
#include "cli.h"
#include "report/report_numbers.h"

using namespace knudsen::test;
namespace analysis = knudsen::analysis;
namespace report = knudsen::report;

namespace {

struct Units {
  std::string dir, system;  // scratch directory, and the flags of the system
};
const Units kUnitD{scratch("units_d1"), "--N 187 --L 1000 --d 1 --T0 1"};
const Units kHalfD{scratch("units_d05"), "--N 187 --L 500 --d 0.5 --T0 1"};

// The md run of the example, in one unit system, as DIR/run.json.
std::string md_run(const Units& u,
                   const std::string& run = "--e 0.9999 --duration 3000 --transient 500 --seed 5") {
  std::system(("mkdir -p " + u.dir).c_str());
  const std::string out = u.dir + "/run.json";
  const CliRun r = run_cli("md " + u.system + " " + run + " --quiet --out " + out);
  INFO(r.err);
  REQUIRE(r.status == 0);
  return out;
}

nlohmann::json fit(const Units& u, const std::string& md, const std::string& weights) {
  const std::string out = u.dir + "/hydro.json";
  const CliRun r = run_cli("hydro " + u.system + " --e 0.9999 --fit " + md + " --fit-weights " +
                           weights + " --points 50 --out " + out);
  INFO(r.err);
  REQUIRE(r.status == 0);
  return read_json(out)["meta"]["fit"];
}

// The report's numbers without those that measure the machine (wall and CPU times, rates).
std::string physics_numbers(const std::string& text) {
  std::istringstream in(text);
  std::string kept;
  for (std::string line; std::getline(in, line);) {
    bool timing = false;
    for (const char* k : {"@wall", "@rate", "@cpu", "@paperhours", "@pert0", "@scenecpu", "@mdwall",
                          "@mdcpu", "kn@cost@table"})
      timing = timing || line.find(k) != std::string::npos;
    if (!timing) kept += line + "\n";
  }
  return kept;
}

}  // namespace

TEST_CASE("One dimensionless system gives the same fit, checks and numbers in two unit systems",
          "[cli][units]") {
  const std::string a = md_run(kUnitD), b = md_run(kHalfD);

  SECTION("hydro --fit finds the same C, with either weights") {
    for (const char* w : {"errors", "uniform"}) {
      const auto fa = fit(kUnitD, a, w), fb = fit(kHalfD, b, w);
      INFO(w << ": C = " << fa["C"] << " at d = 1, " << fb["C"] << " at d = 0.5");
      CHECK(fb["C"].get<double>() == approx(fa["C"].get<double>()));
      CHECK(fb["chi2_reduced"].get<double>() == approx(fa["chi2_reduced"].get<double>()));
      CHECK(fb["L_over_d"].get<double>() == fa["L_over_d"].get<double>());
    }
  }

  const nlohmann::json plan = {
      {"checks",
       {{{"figure", "f"}, {"kind", "mass"}, {"md", "run"}},
        {{"figure", "f"}, {"kind", "dilute-density"}, {"md", "run"}},
        {{"figure", "f"}, {"kind", "dilute-centre-density"}, {"md", "run"}},
        {{"figure", "f"}, {"kind", "dilute-temperature"}, {"md", "run"}},
        {{"figure", "f"}, {"kind", "exchange"}, {"md", "run"}},
        {{"figure", "f"}, {"kind", "x-cm-bound"}, {"md", "run"}}}}};

  SECTION("the checks measure the same values against the same expectations") {
    const auto ca = analysis::run_plan(plan, {kUnitD.dir, ""}),
               cb = analysis::run_plan(plan, {kHalfD.dir, ""});
    REQUIRE(ca.size() == cb.size());
    REQUIRE(ca.size() >= 8);
    for (std::size_t i = 0; i < ca.size(); ++i) {
      INFO(analysis::describe(ca[i]) << "\n" << analysis::describe(cb[i]));
      CHECK(cb[i].quantity == ca[i].quantity);
      CHECK(cb[i].value == approx(ca[i].value));
      CHECK(cb[i].expected == approx(ca[i].expected));
      CHECK(cb[i].tolerance == approx(ca[i].tolerance));
      CHECK(cb[i].passed == ca[i].passed);
    }
  }

  SECTION("the report's numbers are the same, timings aside") {
    const auto na = report::collect_report_numbers(plan, {kUnitD.dir, ""});
    const auto nb = report::collect_report_numbers(plan, {kHalfD.dir, ""});
    const std::string ta = physics_numbers(na.numbers.text()),
                      tb = physics_numbers(nb.numbers.text());
    CHECK(ta.find("kn@run@ndil") != std::string::npos);
    CHECK(ta == tb);
  }
  std::system(("rm -rf " + kUnitD.dir + " " + kHalfD.dir).c_str());
}

TEST_CASE("The rods in the gas are counted alike in two unit systems", "[cli][units][gas]") {
  // N = 20 at e = 0.99: rods leave the cluster often, so there is time at k >= 2 to compare.
  const Units d1{scratch("gas_units_d1"), "--N 20 --L 1000 --d 1 --T0 1"},
      d05{scratch("gas_units_d05"), "--N 20 --L 500 --d 0.5 --T0 1"};
  const std::string run = "--e 0.99 --duration 20000 --transient 500 --seed 5";
  const auto a = read_json(md_run(d1, run + " --bin 10")),
             b = read_json(md_run(d05, run + " --bin 5"));
  const auto &ga = a["meta"]["gas"], &gb = b["meta"]["gas"];
  INFO(ga.dump() << "\n" << gb.dump());
  REQUIRE(ga["episodes"]["count"].get<int>() >= 1);
  REQUIRE(ga["time_fraction"][1].get<double>() > 0.01);
  CHECK(gb["averaged_time_t0"].get<double>() == approx(ga["averaged_time_t0"].get<double>()));
  const auto ta = ga["time_at_k_t0"].get<std::vector<double>>(),
             tb = gb["time_at_k_t0"].get<std::vector<double>>();
  REQUIRE(tb.size() == ta.size());
  for (std::size_t k = 0; k < ta.size(); ++k) CHECK(tb[k] == approx(ta[k]));
  CHECK(gb["episodes"] == ga["episodes"]);
  CHECK(gb["x1"].get<double>() == approx(0.5 * ga["x1"].get<double>()));
  // Sample times are exact in t0, so the episodes are the same bits.
  CHECK(b["replicas"][0]["gas"]["episodes"] == a["replicas"][0]["gas"]["episodes"]);
  std::system(("rm -rf " + d1.dir + " " + d05.dir).c_str());
}
