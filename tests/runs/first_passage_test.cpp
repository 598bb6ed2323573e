// Kaplan-Meier and the median first-passage time against cases computed by hand.
#include "runs/first_passage.h"

#include <cmath>
#include <vector>

#include "approx.h"
#include "observers/cluster_state.h"
#include "runs/ensemble.h"
#include "runs/gas_statistics.h"
#include "runs/summaries.h"

using namespace knudsen;
using knudsen::test::approx;
using runs::Passage;

TEST_CASE("Kaplan-Meier steps down at each event by the share of those still at risk",
          "[runs][first-passage]") {
  // Events at 1, 3, 4; censored at 2 and 5. At risk: 5 at t = 1, 3 at t = 3, 2 at t = 4.
  const std::vector<Passage> p = {{3, true}, {1, true}, {5, false}, {2, false}, {4, true}};
  const auto s = runs::kaplan_meier(p);
  REQUIRE(s.size() == 3);
  CHECK(s[0].t == 1);
  CHECK(s[0].at_risk == 5);
  CHECK(s[0].S == approx(0.8));
  CHECK(s[1].at_risk == 3);
  CHECK(s[1].S == approx(0.8 * 2 / 3));
  CHECK(s[2].at_risk == 2);
  CHECK(s[2].S == approx(0.8 * 2 / 3 / 2));
  // Greenwood: S^2 (1/(5*4) + 1/(3*2) + 1/(2*1)).
  CHECK(s[1].se == approx(s[1].S * std::sqrt(1.0 / 20 + 1.0 / 6)));
  CHECK(s[2].se == approx(s[2].S * std::sqrt(1.0 / 20 + 1.0 / 6 + 1.0 / 2)));
  SECTION("its median is the first event with S at or below one half") {
    const auto m = runs::median_passage(p);
    CHECK(m.replicas == 5);
    CHECK(m.seen == 3);
    REQUIRE(m.known);
    CHECK(m.median == 4);
    // |S - 1/2| <= 1.96 se holds at t = 1 (0.3 <= 1.96 * 0.179), 3 and 4; the last step leaves
    // censored replicas at risk, so the upper end is open.
    CHECK(m.lower == 1);
    CHECK(std::isinf(m.upper));
  }
}

TEST_CASE("A censored replica at an event's time still counts as at risk then",
          "[runs][first-passage]") {
  const auto s = runs::kaplan_meier({{2, false}, {2, true}, {3, true}});
  REQUIRE(s.size() == 2);
  CHECK(s[0].at_risk == 3);
  CHECK(s[0].S == approx(2.0 / 3));
  CHECK(s[1].at_risk == 1);
  CHECK(s[1].S == 0);
  CHECK(s[1].se == 0);
}

TEST_CASE("Four replicas that all passed give the second time and the whole range",
          "[runs][first-passage]") {
  // S = 3/4, 1/2, 1/4, 0 with Greenwood errors 0.217, 0.25, 0.217, 0: the first three hold.
  const auto m = runs::median_passage({{40, true}, {10, true}, {30, true}, {20, true}});
  REQUIRE(m.known);
  CHECK(m.median == 20);
  CHECK(m.lower == 10);
  CHECK(m.upper == 40);
}

TEST_CASE("Where most replicas have not passed, the median is only bounded from below",
          "[runs][first-passage]") {
  const auto m = runs::median_passage({{10, true}, {50, false}, {70, false}, {60, false}});
  CHECK_FALSE(m.known);
  CHECK(m.seen == 1);
  CHECK(m.lower_bound == 70);
  SECTION("none passed at all: the bound is the longest follow-up") {
    const auto n = runs::median_passage({{5, false}, {8, false}});
    CHECK_FALSE(n.known);
    CHECK(n.lower_bound == 8);
    CHECK(runs::kaplan_meier({{5, false}, {8, false}}).empty());
  }
}

TEST_CASE("A run that clustered at once has, after clustering, its own whole-run summaries",
          "[runs][first-passage]") {
  // The packed start at N = 187, e = 0.9999 is one commuter from its first window (tau_c = 0),
  // so the batches after tau_c are all of them, and the bracket of the k >= 2 share closes on
  // the run's own share.
  runs::EnsembleConfig e;
  e.md.system = {187, 1000.0, 1.0, 0.9999, 1.0};
  const double t0 = e.md.system.t0();
  e.md.duration = 2 * observers::ClusterState::kPersist * t0;
  e.md.seed = 3;
  e.md.bin = 10;
  e.replicas = 2;
  const auto res = runs::run_ensemble(e);
  for (const auto& r : res.records) {
    REQUIRE(r.state.clustered);
    REQUIRE(r.state.clustering == 0);
  }
  const auto a = runs::after_clustering(res.records, e.md.system, e.md.bin);
  CHECK(a.replicas == 2);
  CHECK(a.time_t0 == approx(2 * 2 * observers::ClusterState::kPersist));
  for (const char* name : {"dilute_n", "plateau_T", "spread_S"}) {
    const auto whole = runs::observable_summary(res.records, e.md.system, e.md.bin, name);
    const auto& after = std::string(name) == "dilute_n"    ? a.dilute_n
                        : std::string(name) == "plateau_T" ? a.plateau_T
                                                           : a.spread_S;
    CAPTURE(name, whole.value, after.value, whole.error, after.error);
    CHECK(after.value == approx(whole.value, 1e-9));
  }
  const auto h = runs::high_fraction(runs::gas_statistics(res.records));
  CHECK(a.high_lo == approx(h.value).margin(1e-15));
  CHECK(a.high_hi == approx(h.value).margin(1e-15));
}

TEST_CASE("Replicas that did not cluster are left out of the state after clustering",
          "[runs][first-passage]") {
  // N = 20 at e = 0.9999 from the homogeneous start stays a gas beside a cluster for far longer
  // than 2e4 t0 (the runs from the paper's start: about 2e7 t0).
  runs::EnsembleConfig e;
  e.md.system = {20, 1000.0, 1.0, 0.9999, 1.0};
  e.md.init = "homogeneous";
  e.md.duration = 2 * observers::ClusterState::kPersist * e.md.system.t0();
  e.md.seed = 3;
  e.md.bin = 10;
  e.replicas = 2;
  const auto res = runs::run_ensemble(e);
  for (const auto& r : res.records) CHECK_FALSE(r.state.clustered);
  CHECK(runs::after_clustering(res.records, e.md.system, e.md.bin).replicas == 0);
}
