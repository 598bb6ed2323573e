// The verdict rule of the claims table: a verdict by the error when the 3-sigma range of the
// measurement lies wholly inside or wholly outside what the claim allows, else by the sign test
// over the replicas.
#include "analysis/claims.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "analysis/claim_fixtures.h"
#include "analysis/measures.h"
#include "approx.h"

using namespace knudsen::analysis;
using knudsen::test::approx;
using knudsen::test::claim;
using knudsen::test::scene_rows;
using knudsen::test::unconverged;
namespace models = knudsen::models;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

TEST_CASE("A claim is confirmed only when the whole 3-sigma range lies inside its interval",
          "[analysis][claims]") {
  CHECK(verdict(claim(0.05, 0.001, 0.045, 0.055)) == Verdict::Confirmed);
  CHECK(verdict(claim(0.05, 0.00166, 0.045, 0.055)) == Verdict::Confirmed);   // 3s = 0.00498
  CHECK(verdict(claim(0.05, 0.00168, 0.045, 0.055)) == Verdict::NotSettled);  // 3s = 0.00504
  CHECK(verdict(claim(0.05, 0.002, 0.045, 0.055)) == Verdict::NotSettled);
  // An exact number (s = 0) is decided by the interval alone.
  CHECK(verdict(claim(-0.02, 0.0, -kInf, 0.0)) == Verdict::Confirmed);
  CHECK(verdict(claim(0.02, 0.0, -kInf, 0.0)) == Verdict::Disagrees);
}

TEST_CASE("A claim disagrees only when the whole 3-sigma range lies outside its interval",
          "[analysis][claims]") {
  CHECK(verdict(claim(1.0, 0.1, -kInf, 0.0)) == Verdict::Disagrees);    // 1 - 0.3 > 0
  CHECK(verdict(claim(0.25, 0.1, -kInf, 0.0)) == Verdict::NotSettled);  // 0.25 - 0.3 < 0
  CHECK(verdict(claim(-1.0, 0.1, 0.0, kInf)) == Verdict::Disagrees);
  CHECK(verdict(claim(-74.9, 0.0, -kInf, -kInf)) == Verdict::Disagrees);  // log 0 claimed
}

TEST_CASE("A measurement whose error is not converged or not finite settles nothing",
          "[analysis][claims]") {
  CHECK(verdict(claim(0.05, 0.0001, 0.045, 0.055, false)) == Verdict::NotSettled);
  CHECK(verdict(claim(5.0, 0.0001, 0.045, 0.055, false)) == Verdict::NotSettled);
  CHECK(verdict(claim(NAN, 0.0, 0.0, 1.0)) == Verdict::NotSettled);
  CHECK(verdict(claim(0.5, NAN, 0.0, 1.0)) == Verdict::NotSettled);
  CHECK(std::string(verdict_name(Verdict::NotSettled)) == "not settled");
}

TEST_CASE("A run's own summary of an observable sets the claim's error and convergence",
          "[analysis][claims]") {
  // The summaries md writes: {"value", "error", "converged"}; null where not finite.
  knudsen::runs::MdResult m;
  m.sys = {187, 1000.0, 1.0, 0.9999, 1.0};
  m.meta["observables"]["dilute_n"] = {{"value", 0.00123}, {"error", 1e-8}, {"converged", true}};
  m.meta["observables"]["plateau_T"] = {{"value", 0.98}, {"error", nullptr}, {"converged", true}};
  const Observed n = observed_dilute_n(m), T = observed_plateau_T(m);
  CHECK(n.value == 0.00123);
  CHECK(n.error == 1e-8);
  CHECK(n.converged);
  CHECK(std::isnan(T.error));
  m.meta["observables"]["dilute_n"]["converged"] = false;
  CHECK_FALSE(observed_dilute_n(m).converged);
}

TEST_CASE("A claim that is not settled knows how long a run would settle it",
          "[analysis][claims]") {
  // 1 +- 0.1 against [0.9, 2]: the lower end 0.1 away, inside the 3-sigma range.
  Claim c = claim(1.0, 0.1, 0.9, 2.0);
  c.averaged_t0 = 1e6;
  c.needed_t0 = 0;
  SECTION("with an error falling as 1/sqrt(t) the range clears the end at 9 times the run") {
    const Settling s = settling(c);
    CHECK(s.kind == Settling::Kind::SettledBy);
    CHECK(s.t0 == approx(9e6, 1e-12));
  }
  SECTION("a value at an end of the interval is settled by no run length") {
    c.value = 0.905;
    CHECK(settling(c).kind == Settling::Kind::AtEnd);
  }
  SECTION("an error not yet converged needs the summary's own time") {
    c.converged = false;
    c.needed_t0 = 2e7;
    CHECK(settling(c).kind == Settling::Kind::NeedsError);
    CHECK(settling(c).t0 == 2e7);
  }
  SECTION("a settled claim, or one not from a run, needs nothing") {
    CHECK(settling(claim(1.0, 0.01, 0.9, 2.0)).kind == Settling::Kind::None);
    CHECK(settling(claim(1.0, 0.1, 0.9, 2.0)).kind == Settling::Kind::None);
  }
}

TEST_CASE("A claim whose error is not converged is decided when every replica lies on one side",
          "[analysis][claims]") {
  const std::vector<double> above = {2.1, 2.5, 3.0, 2.2, 9.0, 2.05, 2.7, 2.3};
  SECTION("all replicas above the interval: disagrees, by the replicas") {
    const Decision d = decide(unconverged(above, 0.0, 2.0));
    CHECK(d.verdict == Verdict::Disagrees);
    CHECK(d.route == Route::Replicas);
  }
  SECTION("all replicas inside: confirmed, one replica far out on the same side included") {
    CHECK(verdict(unconverged(above, 2.0, 10.0)) == Verdict::Confirmed);
  }
  SECTION("one replica on the other side of the end: not settled") {
    auto v = above;
    v[3] = 1.9;
    CHECK(decide(unconverged(v, 0.0, 2.0)).route == Route::None);
  }
  SECTION("fewer than kMinReplicas replicas decide nothing") {
    const std::vector<double> seven(above.begin(), above.begin() + kMinReplicas - 1);
    CHECK(verdict(unconverged(seven, 0.0, 2.0)) == Verdict::NotSettled);
    CHECK(std::pow(2.0, 1 - kMinReplicas) <= kSignLevel);
    CHECK(std::pow(2.0, 2 - kMinReplicas) > kSignLevel);
  }
  SECTION("a replica whose value is not a number decides nothing") {
    auto v = above;
    v[0] = NAN;
    CHECK(verdict(unconverged(v, 0.0, 2.0)) == Verdict::NotSettled);
  }
  SECTION("a model's values at the replicas' C are decided through C") {
    Claim c = unconverged(above, 0.0, 2.0);
    c.through_c = true;
    CHECK(decide(c).route == Route::ThroughC);
  }
  SECTION("a converged error is decided by the error alone, whatever the replicas") {
    Claim c = unconverged(above, 0.0, 2.0);
    c.converged = true;
    c.value = 2.1;
    c.error = 1.0;
    CHECK(decide(c).verdict == Verdict::NotSettled);
  }
}

namespace {
// The fraction of `trials` sets of kMinReplicas replicas, drawn by `draw`, that the rule decides
// against [lo, hi].
template <class Draw>
double decided_fraction(std::mt19937_64& rng, int trials, double lo, double hi, Draw draw) {
  int decided = 0;
  for (int t = 0; t < trials; ++t) {
    std::vector<double> v(kMinReplicas);
    for (auto& x : v) x = draw(rng);
    decided += verdict(unconverged(v, lo, hi)) != Verdict::NotSettled;
  }
  return static_cast<double>(decided) / trials;
}
}  // namespace

TEST_CASE(
    "On heavy-tailed replicas whose median sits at an end the rule decides falsely less "
    "often than its level",
    "[analysis][claims]") {
  // Any verdict is false here: the truth lies on the end. Three binomial standard errors of
  // slack on the rate.
  const std::uint64_t seed = 20261221;
  const int trials = 40000;
  std::mt19937_64 rng(seed);
  const double slack = 3 * std::sqrt(kSignLevel / trials);
  SECTION("Cauchy replicas (no mean, no variance)") {
    std::cauchy_distribution<double> cauchy(0.0, 1.0);
    const double rate = decided_fraction(rng, trials, 0.0, 1.0, cauchy);
    CAPTURE(seed, trials, kMinReplicas, rate, kSignLevel);
    CHECK(rate <= kSignLevel + slack);
  }
  SECTION("normal replicas, one in eight a thousand times wider (one replica far out)") {
    std::normal_distribution<double> normal(0.0, 1.0);
    std::bernoulli_distribution far(1.0 / kMinReplicas);
    const double rate = decided_fraction(rng, trials, 0.0, 1.0, [&](std::mt19937_64& g) {
      return normal(g) * (far(g) ? 1000.0 : 1.0);
    });
    CAPTURE(seed, trials, kMinReplicas, rate, kSignLevel);
    CHECK(rate <= kSignLevel + slack);
  }
}

TEST_CASE(
    "On replicas made of rare heavy-tailed events whose mean sits at an end the rule's "
    "false-decision rate is what docs/claims.md states",
    "[analysis][claims]") {
  // Each replica: the mean of its Poisson(events) rare events, each of Pareto(2.5) size (finite
  // variance, infinite skewness), plus a small normal noise; the true mean (the interval's lower
  // end) lies above the median, so "every replica below" comes too often when events are few.
  const std::uint64_t seed = 7;
  const int trials = 40000;
  std::mt19937_64 rng(seed);
  const double alpha = 2.5, mean_event = alpha / (alpha - 1);
  const auto rate_at = [&](double events) {
    std::poisson_distribution<int> count(events);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::normal_distribution<double> noise(0.0, 0.05);
    return decided_fraction(rng, trials, mean_event, mean_event + 10, [&](std::mt19937_64& g) {
      const int k = count(g);
      double sum = 0;
      for (int i = 0; i < k; ++i) sum += std::pow(1 - u(g), -1 / alpha);
      return sum / events + noise(g);
    });
  };
  const double many = rate_at(100), few = rate_at(3);
  CAPTURE(seed, trials, kMinReplicas, many, few, kSignLevel);
  CHECK(many <= kSignLevel + 3 * std::sqrt(kSignLevel / trials));
  CHECK(few > kSignLevel);  // the limitation docs/claims.md states
}

TEST_CASE("The rule decides when the replicas agree on a side", "[analysis][claims]") {
  const std::uint64_t seed = 11;
  const int trials = 2000;
  std::mt19937_64 rng(seed);
  std::cauchy_distribution<double> far_above(1000.0, 1.0);
  const double rate = decided_fraction(rng, trials, -1.0, 1.0, far_above);
  CAPTURE(seed, trials, rate);
  CHECK(rate > 0.99);
}

TEST_CASE("A claim judged in several scenes holds only where every scene confirms it",
          "[analysis][claims]") {
  SECTION("every scene inside: confirmed, one claim of three rows") {
    const auto v = claim_verdicts(scene_rows({0.002, 0.004, 0.005}));
    REQUIRE(v.size() == 1);
    CHECK(v[0].verdict == Verdict::Confirmed);
    CHECK(v[0].rows == 3);
  }
  SECTION("one scene outside: disagrees, naming it, whatever the others") {
    const auto v = claim_verdicts(scene_rows({0.002, 0.054, 0.0095}));
    REQUIRE(v.size() == 1);
    CHECK(v[0].verdict == Verdict::Disagrees);
    CHECK(v[0].disagreeing == std::vector<std::string>{"scene1"});
    CHECK(v[0].unsettled == std::vector<std::string>{"scene2"});  // 0.0095 + 3 s > 0.01
  }
  SECTION("no scene outside and one undecided: not settled") {
    CHECK(claim_verdicts(scene_rows({0.002, 0.0095}))[0].verdict == Verdict::NotSettled);
  }
}

namespace {

// An MD result of the hybrid model's shape with a logistic edge of scale a at x̃1 + shift: its
// boundary region is x̃1 + shift -+ a ln 9. Its summaries are the given values with tiny,
// converged errors; its profile's errors converged.
knudsen::runs::MdResult edge_md(int N, double a, double shift) {
  knudsen::runs::MdResult m;
  m.sys = {N, 1000.0, 1.0, 0.9999, 1.0};
  m.bin = 1;
  const double x1 = m.sys.x1_packed(), nd = 1 / (m.sys.L_over_d() - N);
  for (int k = 0; k < 1000; ++k) {
    const double x = k + 0.5, s = 1 / (1 + std::exp(-(x - x1 - shift) / a));
    m.x.push_back(x);
    m.n.push_back(nd + (1 - nd) * s);
    m.n_err.push_back(1e-6);
    m.T.push_back(1 - s);
    m.T_err.push_back(1e-4);
    m.E.push_back(0);
    m.E_err.push_back(0);
  }
  m.meta["errors"]["all_converged"] = true;
  return m;
}

void summary(knudsen::runs::MdResult& m, const char* name, double v, double err) {
  m.meta["observables"][name] = {{"value", v}, {"error", err}, {"converged", true}};
}

}  // namespace

TEST_CASE("Each claim's band holds the paper's statement on a profile that obeys it",
          "[analysis][claims]") {
  auto m = edge_md(187, 3.0, 0.0);
  SECTION("Eq. (17): one rod over its centre's range is agreement at the model's resolution") {
    summary(m, "dilute_n", commuter_centre_density(m.sys), 1e-8);
    const Claim c = eq17_claim(m, "edge", observed_dilute_n(m));
    CAPTURE(c.lo, c.hi, c.value);
    CHECK(verdict(c) == Verdict::Confirmed);
    CHECK(c.source == ToleranceSource::PhysicalScale);
    summary(m, "dilute_n", 2 * commuter_density(m.sys), 1e-8);  // a second rod in the gas
    CHECK(verdict(eq17_claim(m, "edge", observed_dilute_n(m))) == Verdict::Disagrees);
  }
  SECTION("footnote 27: the linear form itself, and the 5 % loss at N = 567") {
    summary(m, "plateau_T", 1 - (m.sys.N - 1) * (1 - m.sys.e), 1e-5);
    CHECK(verdict(plateau_claim(m, "edge", observed_plateau_T(m))) == Verdict::Confirmed);
    auto big = edge_md(567, 3.0, 0.0);
    summary(big, "plateau_T", 1 - 566 * 1e-4, 1e-4);  // the footnote's own 5.66 %
    const Claim loss = energy_loss_claim(big, "edge");
    CAPTURE(loss.lo, loss.hi, loss.value);
    CHECK(verdict(loss) == Verdict::Confirmed);
    summary(big, "plateau_T", 0.92, 1e-4);  // an 8 % loss
    CHECK(verdict(energy_loss_claim(big, "edge")) == Verdict::Disagrees);
  }
  SECTION("E_exch peaks at the edge: inside the boundary region, not past it") {
    summary(m, "exch_peak_x", m.sys.x1_packed() + 2, 0.1);
    CHECK(verdict(exchange_peak_claim(m, "edge")) == Verdict::Confirmed);
    summary(m, "exch_peak_x", m.sys.x1_packed() + 30, 0.1);  // 30 d into the cluster
    CHECK(verdict(exchange_peak_claim(m, "edge")) == Verdict::Disagrees);
  }
  SECTION("the hybrid model's step: inside the MD's boundary region") {
    CHECK(verdict(hybrid_density_claim(m, {}, "edge")) == Verdict::Confirmed);
    auto shifted = edge_md(187, 3.0, -40.0);  // the MD's edge 40 d before x1
    const Claim c = hybrid_density_claim(shifted, {}, "edge");
    CAPTURE(c.value, c.lo, c.hi);
    CHECK(c.value == approx(40, 0, 0.05));
    CHECK(verdict(c) == Verdict::Disagrees);
  }
  SECTION("the MD temperature is flat across the gas") {
    const auto flat = temperature_shape_claims(m, {}, "edge");
    REQUIRE(flat.size() == 1);
    CAPTURE(flat[0].value, flat[0].error);
    CHECK(verdict(flat[0]) == Verdict::Confirmed);
  }
}

TEST_CASE("The transition narrows when both of its halves narrow", "[analysis][claims]") {
  const auto wide = edge_md(187, 8.0, 0.0), sharp = edge_md(187, 3.0, 0.0);
  const auto rows = narrowing_claims(wide, sharp, {}, {}, "wide", "sharp");
  REQUIRE(rows.size() == 2);
  for (const auto& c : rows) {
    CAPTURE(c.key, c.value);
    CHECK(c.value == approx(3.0 / 8.0 - 1, 0, 0.01));
    CHECK(c.group == "narrows");
  }
  CHECK(rows[0].scene == "density");
  CHECK(rows[1].scene == "temperature");
}

namespace {

// A fit of C = 600 at N = 187, e = 0.9999, with eight replicas' leave-one-out values.
knudsen::analysis::ModelData fitted_model(std::vector<double> loo) {
  knudsen::analysis::ModelData h;
  h.sys = {187, 1000.0, 1.0, 0.9999, 1.0};
  h.meta["params"]["model"] = "vdw";
  h.meta["C"] = 600.0;
  h.meta["fit"] = {{"C", 600.0}, {"C_leave_one_out", std::move(loo)}, {"converged", false}};
  return h;
}

}  // namespace

TEST_CASE("The route through C evaluates the model at each replica's C", "[analysis][claims]") {
  const std::vector<double> loo = {590, 600, 610, 605, 595, 602, 598, 600};
  const auto h = fitted_model(loo);
  SECTION("the replicas' C are the jackknife pseudo-values") {
    const auto cs = replica_cs(h);
    REQUIRE(cs.size() == 8);
    for (std::size_t j = 0; j < cs.size(); ++j) CHECK(cs[j] == approx(8 * 600.0 - 7 * loo[j]));
  }
  SECTION("the model at every replica's C conserves the rods") {
    const auto mass =
        through_c(h, h, [&](const models::ExactSolution& s) { return s.mass_left_of(1000.0); });
    REQUIRE(mass.size() == 8);
    for (double v : mass) CHECK(v == approx(187, 1e-9));
  }
  SECTION("the paper's numerical x1 lies before the wall at every replica's C") {
    Claim c = vanishing_claim(h, h, "model");
    c.converged = false;  // C not converged: the route through C decides
    CAPTURE(c.replicas);
    const Decision d = decide(c);
    CHECK(d.verdict == Verdict::Confirmed);
    CHECK(d.route == Route::ThroughC);
  }
  SECTION("the model's half-density point lies just past x1 and moves towards it as C grows") {
    const auto low = model_at(h, 600.0), high = model_at(h, 6000.0);
    const double a = model_half_point(*low), b = model_half_point(*high);
    CAPTURE(a, b);
    CHECK(low->at_position(a).n == approx(0.5, 1e-9));
    CHECK(b < a);
    CHECK(b > h.sys.x1_packed() - 1);
  }
  SECTION("a replica whose C is not positive settles nothing") {
    auto bad = loo;
    bad[3] = 8 * 600.0 / 7 + 1;  // its pseudo-value is negative
    Claim c = vanishing_claim(fitted_model(bad), fitted_model(bad), "model");
    c.converged = false;
    CHECK(std::isnan(c.replicas[3]));
    CHECK(verdict(c) == Verdict::NotSettled);
  }
}

TEST_CASE("One C serves two scenes when their intervals of C meet", "[analysis][claims]") {
  CProfile a, b;
  a.lo = 500, a.hi = 700, a.fitted = 600, a.chi2_allowed = 1.1;
  b.lo = 650, b.hi = 900, b.fitted = 800, b.chi2_allowed = 1.1;
  CHECK(verdict(one_c_claim(a, b, "a", "b", {})) == Verdict::Confirmed);
  b.lo = 2000, b.hi = 3000;
  const Claim apart = one_c_claim(a, b, "a", "b", {});
  CHECK(apart.value == approx(std::log10(2000.0 / 700.0)));
  CHECK(verdict(apart) == Verdict::Disagrees);
  SECTION("a scene where the model lies within the MD errors at no C decides nothing") {
    b.lo = b.hi = NAN;
    const Claim none = one_c_claim(a, b, "a", "b", {3000});
    CHECK(verdict(none) == Verdict::NotSettled);
    CHECK(none.unsettled == Unsettled::NoCWithinErrors);
  }
}

TEST_CASE("The profile in C finds the C of a model profile", "[analysis][claims]") {
  // MD data that are the model itself at C = 1000 (bin averages), with small errors: the
  // interval holds 1000, and the model at C = 100 lies far outside the errors.
  const auto h = fitted_model({600, 600, 600, 600, 600, 600, 600, 600});
  const auto sol = model_at(h, 1000.0);
  knudsen::runs::MdResult md;
  md.sys = h.sys;
  md.bin = 1;
  for (int k = 0; k < 1000; ++k) {
    md.x.push_back(k + 0.5);
    md.n.push_back(sol->mass_left_of(k + 1.0) - sol->mass_left_of(k));
    md.n_err.push_back(1e-3);
  }
  const CProfile p = c_profile(md, h);
  CAPTURE(p.lo, p.hi, p.least_chi2);
  CHECK(p.lo <= 1000.0 * 1.0001);
  CHECK(p.hi >= 1000.0 * 0.9999);
  CHECK(p.lo > 100.0);
  CHECK(p.least_chi2 < 1e-6);
}
