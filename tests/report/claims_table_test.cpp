// The claims table and claims.json: each claim's verdict, route and time to settle in the
// report's words.
#include "report/claims_table.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "analysis/claim_fixtures.h"
#include "report/claims_json.h"
#include "report/claims_text.h"

using namespace knudsen::analysis;
using namespace knudsen::report;
using knudsen::test::claim;
using knudsen::test::scene_rows;
using knudsen::test::unconverged;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
// The numbers file of the claims table of these claims.
std::string table_numbers(const std::vector<Claim>& claims) {
  LatexNumbers out;
  claims_numbers(out, claims);
  return out.text();
}
bool says(const std::string& tex, const std::string& what) {
  return tex.find(what) != std::string::npos;
}
}  // namespace

TEST_CASE("A claim that is not settled says how long a run would settle it", "[report][claims]") {
  // 1 +- 0.1 against [0.9, 2]: the lower end 0.1 away, inside the 3-sigma range.
  Claim c = claim(1.0, 0.1, 0.9, 2.0);
  c.averaged_t0 = 1e6;
  c.needed_t0 = 0;
  SECTION("with an error falling as 1/sqrt(t) the range clears the end at 9 times the run") {
    REQUIRE(verdict(c) == Verdict::NotSettled);
    CAPTURE(settling_time(c));
    CHECK(settling_time(c).find("$9\\times10^{6}\\,t_0$") != std::string::npos);
  }
  SECTION("a measured error law sets the exponent") {
    c.beta = 1.0;
    c.beta_measured = true;
    CAPTURE(settling_time(c));
    CHECK(settling_time(c).find("$3\\times10^{6}\\,t_0$") != std::string::npos);
    CHECK(settling_time(c).find("measured") != std::string::npos);
  }
  SECTION("a value at an end of the interval is settled by no run length") {
    c.value = 0.905;
    CHECK(settling_time(c).find("no run length") != std::string::npos);
  }
  SECTION("an error not yet converged needs the summary's own time") {
    c.converged = false;
    c.needed_t0 = 2e7;
    CHECK(settling_time(c).find("$2\\times10^{7}\\,t_0$") != std::string::npos);
  }
  SECTION("a settled claim, or one not from a run, says nothing") {
    CHECK(settling_time(claim(1.0, 0.01, 0.9, 2.0)).empty());
    Claim untimed = claim(1.0, 0.1, 0.9, 2.0);
    CHECK(settling_time(untimed).empty());
  }
}

TEST_CASE("claims.json and the report's macros give every claim its verdict and route",
          "[report][claims]") {
  Claim by_error = claim(0.05, 0.001, 0.045, 0.055);
  by_error.key = by_error.group = "loss";
  by_error.source_text = "approximately 5%";
  Claim by_replicas = unconverged({3, 4, 5, 6, 7, 8, 9, 10}, -kInf, 2.0);
  by_replicas.key = by_replicas.group = "onec";
  by_replicas.through_c = true;
  by_error.starts = {"cluster"};
  const std::vector<Claim> claims = {by_error, by_replicas};
  const auto j = claims_json(claims, nlohmann::json::object());
  REQUIRE(j.at("claims").size() == 2);
  const auto& a = j.at("claims").at(0);
  const auto& b = j.at("claims").at(1);
  CAPTURE(j.dump(1));
  CHECK(a.at("verdict") == "confirmed");
  CHECK(a.at("tolerance_source").at("text") == "approximately 5%");
  CHECK(a.at("rows").at(0).at("route") == "error");
  CHECK(a.at("rows").at(0).at("time_to_settle").is_null());
  // A row says which start its MD runs took; a row on models alone has none.
  CHECK(a.at("rows").at(0).at("holds_for_start") ==
        nlohmann::json::array({"packed (the release's start)"}));
  CHECK(b.at("rows").at(0).at("holds_for_start").is_null());
  CHECK(b.at("verdict") == "disagrees");
  CHECK(b.at("rows").at(0).at("route") == "through C");
  CHECK(b.at("rows").at(0).at("allowed").at(0) == "-inf");
  CHECK(b.at("rows").at(0).at("sign_test_values").size() == 8);
  CHECK(j.at("rule").at("sign_test_level") == kSignLevel);
  CHECK(j.at("counts").at("claims").at("confirmed") == 1);
  const std::string tex = table_numbers(claims);
  CAPTURE(tex);
  CHECK(says(tex, "kn@claims@loss\\endcsname{confirmed}"));
  CHECK(says(tex, "kn@claims@onecroute\\endcsname{through C}"));
  CHECK(says(tex, "kn@claims@onechi\\endcsname{10.0}"));
  CHECK(says(tex, "(through C)"));  // the list of disagreements
}

TEST_CASE("The claims table's headline counts claims, the rows apart", "[report][claims]") {
  auto all = scene_rows({0.002, 0.054});
  Claim other = claim(0.5, 0.01, 0.4, 0.6);
  other.key = other.group = "linear";
  all.push_back(other);
  const std::string tex = table_numbers(all);
  CAPTURE(tex);
  CHECK(says(tex, "kn@claims@n\\endcsname{2}"));
  CHECK(says(tex, "kn@claims@rows\\endcsname{3}"));
  CHECK(says(tex, "kn@claims@counts\\endcsname{1 is confirmed, 1 disagrees and none"));
  CHECK(says(tex, "kn@claims@rowcounts\\endcsname{2 are confirmed, 1 disagrees"));
}

TEST_CASE("A row says in words why nothing decides it", "[report][claims]") {
  CProfile a, b;
  a.lo = 500, a.hi = 700, a.fitted = 600, a.chi2_allowed = 1.1;
  b.lo = b.hi = NAN, b.fitted = 800;
  const ClaimWords w = claim_words(one_c_claim(a, b, "a", "b", {3000}));
  CAPTURE(w.unsettled);
  CHECK(says(w.unsettled, "does not determine"));
  CHECK(says(w.unsettled, "a factor $5.00$ apart"));
  CHECK(says(w.measured, "\\texttt{b} none"));
}
