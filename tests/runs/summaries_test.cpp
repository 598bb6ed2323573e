// The replica scatter and the converged rule on values with known answers.
#include "runs/summaries.h"

#include <cmath>
#include <random>

#include "approx.h"
#include "observers/exact_profile.h"
#include "runs/ensemble.h"
#include "runs/synthetic_records.h"

using namespace knudsen;
using knudsen::test::approx;

TEST_CASE("The replica error of equal-weight replicas is s / sqrt(R)", "[runs]") {
  std::vector<runs::ReplicaValue> v;
  for (double x : {1.0, 2.0, 4.0, 5.0}) v.push_back({x, 1.0, 2.0, 1000, true});
  const auto s = runs::summarise(v);
  // mean 3, sample variance (4 + 1 + 1 + 4) / 3
  CHECK(s.value == approx(3.0));
  CHECK(s.error_replicas == approx(std::sqrt(10.0 / 3 / 4)));
  CHECK(s.error_blocking == approx(std::sqrt(4 * 1.0 / 16)));
  CHECK(s.error == approx(std::max(s.error_blocking, s.error_replicas)));
}

TEST_CASE("Unequal weights: a replica twice as long counts as two", "[runs]") {
  // Replicas (value, weight) (1, 2), (3, 1), (3, 1) against (1, 1), (1, 1), (3, 1), (3, 1): the
  // same pooled sample, so the same mean; the error formula reduces to s^2 / R for the second.
  std::vector<runs::ReplicaValue> a = {
      {1, 0.5, 2, 100, true}, {3, 1, 1, 100, true}, {3, 1, 1, 100, true}};
  const auto s = runs::summarise(a);
  CHECK(s.value == approx(2.0));
  // sum w^2 = 6/16, sum w (x - m)^2 = 1, so var = (6/16) / (10/16) = 0.6
  CHECK(s.error_replicas == approx(std::sqrt(0.6)));
}

TEST_CASE("Replicas that scatter as their blocking errors say are converged", "[runs]") {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0.0, 0.01);
  int converged = 0;
  const int trials = 200;
  for (int t = 0; t < trials; ++t) {
    std::vector<runs::ReplicaValue> v;
    for (int i = 0; i < 8; ++i) v.push_back({1 + g(rng), 0.01, 1.0, 64, true});
    converged += runs::summarise(v).converged;
  }
  // The interval is the two-sided 99% one of F(7, nu): about 1% of honest runs are flagged.
  CAPTURE(converged);
  CHECK(converged >= trials * 0.95);
}

TEST_CASE("One replica, or a blocking plateau not reached, is never converged", "[runs]") {
  const auto one = runs::summarise({{1.0, 0.1, 1.0, 64, true}});
  CHECK_FALSE(one.converged);
  CHECK(std::isnan(one.error_replicas));
  CHECK(one.error == approx(0.1));
  const auto plateau = runs::summarise({{1.0, 0.1, 1.0, 64, true}, {1.05, 0.1, 1.0, 8, false}});
  CHECK_FALSE(plateau.converged);
  CHECK(plateau.reason().find("plateau") != std::string::npos);
}

namespace {
// Records of two replicas whose expansions reached the given depths, `apart` time units from
// one start to the next (t0 = 1).
std::vector<runs::ReplicaRecord> with_expansions(const std::vector<double>& depths,
                                                 double apart = 1e5) {
  runs::ReplicaRecord r;
  r.averaged_time = 1e6;
  std::vector<observers::Expansion> xs;
  for (std::size_t i = 0; i < depths.size(); ++i)
    xs.push_back({i * apart, 10.0, depths[i], 1.0, 0.5, 0.0});
  r.expansions =
      observers::digest_expansions(xs, observers::GasCount::kMerge, 0, 0, r.averaged_time);
  return {r, r};
}

// A converged summary of 1 with a 1% error, before the rare-event requirement.
runs::Summary converged_one_percent() {
  runs::Summary s;
  s.value = 1.0;
  s.error = 0.01;
  s.converged = true;
  return s;
}
}  // namespace

TEST_CASE("Deep expansions: a run that reached half way needs ten deep ones", "[runs]") {
  const runs::Summary ok = converged_one_percent();
  SECTION("A cluster that never left a quarter of the free length asks nothing") {
    auto s = ok;
    runs::require_deep_expansions(s,
                                  runs::deep_expansions(with_expansions({0.12, 0.2, 0.24}), 1.0));
    CHECK(s.converged);
    CHECK(s.needed_time == 0);
    // A 1% error from 1% at 2e6: the same time.
    CHECK(s.time_for_1pct == approx(2e6));
  }
  SECTION("Reaching 0.3 with no deep expansion asks for ten times the run") {
    auto s = ok;
    const auto d = runs::deep_expansions(with_expansions({0.3}), 1.0);
    CHECK(d.deep == 0);
    runs::require_deep_expansions(s, d);
    CHECK_FALSE(s.converged);
    CHECK(s.needed_time == approx(10 * 2e6));
  }
  SECTION("Four deep ones in each of two replicas are not yet enough, five are") {
    auto s = ok;
    runs::require_deep_expansions(
        s, runs::deep_expansions(with_expansions({0.6, 0.7, 0.8, 0.95}), 1.0));
    CHECK_FALSE(s.converged);
    CHECK(s.needed_time == approx(10 * 2e6 / 8));
    auto t = ok;
    const auto d = runs::deep_expansions(with_expansions({0.6, 0.7, 0.8, 0.95, 0.5}), 1.0);
    CHECK(d.into_window == 2);
    runs::require_deep_expansions(t, d);
    CHECK(t.converged);
  }
}

TEST_CASE("Rare events count as independent episodes, not one by one", "[runs]") {
  const runs::Summary ok = converged_one_percent();
  SECTION("Twenty deep expansions a few t0 apart in each replica are two episodes, too few") {
    // As in a multi-commuter stay: the edge's depth jumps at every pass of the second rod.
    const auto d = runs::deep_expansions(with_expansions(std::vector<double>(20, 0.6), 3.0), 1.0);
    CAPTURE(d.deep, d.deep_episodes, d.needed_time);
    CHECK(d.deep == 40);
    CHECK(d.deep_episodes == 2);
    auto s = ok;
    runs::require_deep_expansions(s, d);
    CHECK_FALSE(s.converged);
    CHECK(s.reason().find("2 independent episodes (of 40 expansions)") != std::string::npos);
  }
  SECTION("The same expansions spread over the run are forty episodes, enough") {
    const auto d = runs::deep_expansions(with_expansions(std::vector<double>(20, 0.6), 4e4), 1.0);
    CHECK(d.deep_episodes == 40);
    auto s = ok;
    runs::require_deep_expansions(s, d);
    CHECK(s.converged);
  }
  SECTION("One multi-commuter episode asks for ten") {
    auto records = with_expansions({});
    records[0].gas.episodes.push_back({1e5, 6.4e5, 2, {6.4e5}});
    const auto d = runs::deep_expansions(records, 1.0);
    CHECK(d.gas_episodes == 1);
    CHECK(d.needed_time == approx(10 * 2e6));
    auto s = ok;
    runs::require_deep_expansions(s, d);
    CHECK_FALSE(s.converged);
    CHECK(s.reason().find("multi-commuter") != std::string::npos);
  }
  SECTION("Twenty episodes are enough when they share the time, not when one holds it") {
    auto equal = with_expansions({}), bunched = with_expansions({});
    for (int i = 0; i < 10; ++i)
      for (auto* r : {&equal[0], &equal[1], &bunched[0], &bunched[1]})
        r->gas.episodes.push_back({2e4 * (i + 1), 100.0, 2, {100.0}});
    bunched[0].gas.episodes[3].duration = 1e5;  // one long stay among short ones
    const auto de = runs::deep_expansions(equal, 1.0), db = runs::deep_expansions(bunched, 1.0);
    CHECK(de.gas_episodes == 20);
    CHECK(db.gas_episodes == 20);
    CHECK(de.gas_effective == approx(20.0));
    // (1e5 + 1900)^2 / (1e10 + 19 * 1e4)
    CHECK(db.gas_effective == approx(1.0383413, 1e-6));
    auto s = ok, t = ok;
    runs::require_deep_expansions(s, de);
    runs::require_deep_expansions(t, db);
    CHECK(s.converged);
    CAPTURE(t.reason());
    CHECK_FALSE(t.converged);
    CHECK(t.reason().find("worth 1 by their durations") != std::string::npos);
    CHECK(db.needed_time == approx(10 * 2e6 / db.gas_effective));
  }
  SECTION("Episodes that cover most of the run are its normal state and ask nothing") {
    auto records = with_expansions({});
    // Each replica one endless episode from its start, the second still open at the end.
    records[0].gas.episodes.push_back({0, 9e5, 3, {9e5}});
    records[1].gas.episodes.push_back({1e5, NAN, 2, {9e5}});
    const auto d = runs::deep_expansions(records, 1.0);
    CHECK(d.gas_episodes == 2);
    CHECK(d.gas_coverage == approx(0.9));
    CHECK(d.needed_time == 0);
    auto s = ok;
    runs::require_deep_expansions(s, d);
    CHECK(s.converged);
    // In their first tenth (10 of 100 batches of 1e4) they cover it all.
    for (auto& r : records) r.batch_length = 1e4;
    CHECK(runs::episode_coverage(records, 1.0, 10) == approx(0.5 * (1 + 0)));
  }
}

TEST_CASE(
    "A run that saw no multi-commuter episode is too short when a longer run knows their rate",
    "[runs]") {
  const runs::Summary ok = converged_one_percent();  // 2e6 t0 of averaging in all
  const auto d = runs::deep_expansions(with_expansions({}), 1.0);
  REQUIRE(d.gas_episodes == 0);
  SECTION("without a reference nothing is asked") {
    auto s = ok;
    runs::require_deep_expansions(s, d);
    CHECK(s.converged);
  }
  SECTION("a reference with 4 episodes in 5e7 t0 asks for 1.25e8 t0, and names itself") {
    const runs::KnownGasRate known{"long.json", 4, 5e7};
    auto s = ok;
    runs::require_deep_expansions(s, d, &known, 1.0);
    CAPTURE(s.reason());
    CHECK_FALSE(s.converged);
    CHECK(s.needed_time == approx(1.25e8));
    CHECK(s.time_for_1pct == approx(1.25e8));
    CHECK(s.reason().find("long.json saw 4") != std::string::npos);
  }
  SECTION("in another time unit the same reference asks for the same t0") {
    const double t0 = 4;  // records in time units of t0 / 4: 2e6 t0 are 8e6 units
    auto records = with_expansions({});
    for (auto& r : records) r.averaged_time *= t0;
    const auto d4 = runs::deep_expansions(records, t0);
    const runs::KnownGasRate known{"long.json", 4, 5e7};
    auto s = ok;
    runs::require_deep_expansions(s, d4, &known, t0);
    CHECK_FALSE(s.converged);
    CHECK(s.needed_time / t0 == approx(1.25e8));
  }
  SECTION("a reference whose episodes are its normal state asks nothing") {
    runs::KnownGasRate known{"long.json", 4, 5e7};
    known.coverage = 0.99;
    auto s = ok;
    runs::require_deep_expansions(s, d, &known, 1.0);
    CHECK(s.converged);
  }
  SECTION("a reference whose rate this run's length covers asks nothing") {
    const runs::KnownGasRate known{"long.json", 40, 5e6};  // 10 in 1.25e6 t0 < 2e6 t0
    auto s = ok;
    runs::require_deep_expansions(s, d, &known, 1.0);
    CHECK(s.converged);
  }
}

// A profile whose every batch holds N - 1 rods packed against the right wall and the commuter
// spread evenly over [0, x1], plus `extra` rods spread evenly over the `over` bins left of x1.
namespace {
observers::ExactProfile cluster_profile(const engine::System& s, double extra, int over) {
  const double tb = 10;
  observers::ExactProfile p(s.L, s.d, tb);
  const double x1 = s.L - (s.N - 1) * s.d;
  for (int b = 0; b < 4; ++b) {
    for (int j = 0; j < s.N - 1; ++j) p.add_point(s.L - (j + 0.5) * s.d, 0, tb);
    for (int k = 0; k < p.bins() && (k + 1) * s.d <= x1; ++k) {
      const double centre = (k + 0.5) * s.d;
      double share = tb * s.d / x1;
      if (centre > x1 - over * s.d) share += extra * tb / over;
      p.add_point(centre, 0, share);
    }
    p.close_batch();
  }
  return p;
}
}  // namespace

TEST_CASE("S counts the rods beyond the commuter found left of the packed boundary", "[runs]") {
  // The same dimensionless system in two unit systems gives the same count of rods.
  const engine::System s =
      GENERATE(engine::System{187, 1000, 1, 0.99, 1}, engine::System{187, 500, 0.5, 0.99, 0.25});
  CAPTURE(s.L, s.d);
  SECTION("a packed cluster and one commuter have S = 0 in every batch") {
    for (double S : runs::observable_series(cluster_profile(s, 0, 10), s).spread)
      CHECK(S == approx(0, 0, 1e-9));
  }
  SECTION("one more rod spread left of x1 gives S = 1, however wide the spread") {
    for (int over : {1, 10, 100})
      for (double S : runs::observable_series(cluster_profile(s, 1, over), s).spread)
        CHECK(S == approx(1, 1e-9));
  }
}

TEST_CASE("The drift is computed, and every reason listed, when another test already failed",
          "[runs]") {
  // One replica (no scatter to compare with) rising from 1 to 1.03 over 256 batches under noise
  // of 0.01 a batch: its first tenth and second half differ by about 0.02, some ten of their
  // blocking errors.
  const engine::System sys{10, 1000.0, 1.0, 0.9, 1.0};
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g(0.0, 0.01);
  const auto records =
      test::synthetic_records(1, 256, [&](int b) { return 1 + 0.03 * b / 256 + g(rng); });
  const auto s = runs::observable_summary(records, sys, 1.0, "spread_S", 256);
  CAPTURE(s.drift, s.reason());
  CHECK_FALSE(s.converged);
  CHECK(s.reason().find("one replica") != std::string::npos);
  CHECK(s.reason().find("drifts") != std::string::npos);
  CHECK(s.reasons.size() >= 2);
  CHECK(s.drift > runs::kDriftLimit);
}

TEST_CASE("Every summary carries its drift, the E_exch peak and the centre of mass included",
          "[runs]") {
  const engine::System sys{10, 1000.0, 1.0, 0.9, 1.0};
  std::mt19937_64 rng(6);
  std::normal_distribution<double> g(0.0, 0.01);
  const auto records = test::synthetic_records(4, 256, [&](int) { return 1.0 + g(rng); });
  for (const auto& name : runs::summary_names()) {
    const auto s = runs::observable_summary(records, sys, 1.0, name, 256);
    CAPTURE(name, s.drift, s.reason());
    CHECK(std::isfinite(s.drift));
  }
}

TEST_CASE("One replica that carries the jump is caught by the concentration test", "[runs]") {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> g(0.0, 0.01);
  auto replicas = [&](double jump) {
    std::vector<runs::ReplicaValue> v;
    for (int i = 0; i < 8; ++i)
      v.push_back({1 + g(rng) + (i == 3 ? jump : 0), 0.01, 1.0, 64, true, i});
    return v;
  };
  SECTION("Normal replicas pass it about as often as its 1% level says") {
    int caught = 0;
    for (int t = 0; t < 400; ++t) {
      const auto v = replicas(0);
      auto s = runs::summarise(v);
      runs::require_no_concentration(s, v);
      caught += s.G > s.G_limit;
    }
    CAPTURE(caught);
    CHECK(caught <= 12);
  }
  SECTION("A jump of ten deviations in replica 3 is named") {
    const auto v = replicas(0.1);
    auto s = runs::summarise(v);
    runs::require_no_concentration(s, v);
    CAPTURE(s.G, s.G_limit, s.reason());
    CHECK_FALSE(s.converged);
    CHECK(s.furthest == 3);
    CHECK(s.reason().find("replica 3 carries the scatter") != std::string::npos);
  }
  SECTION("Three replicas are too few to test") {
    std::vector<runs::ReplicaValue> v = {
        {1, 0.1, 1, 64, true, 0}, {1, 0.1, 1, 64, true, 1}, {9, 0.1, 1, 64, true, 2}};
    auto s = runs::summarise(v);
    runs::require_no_concentration(s, v);
    CHECK(std::isnan(s.G));
  }
}
