// The state of the rods on constructed configurations of each state, on sample sequences whose
// passages are known, across a checkpoint, and on real runs: a dense homogeneous gas at N = 567
// is never one commuter, the packed start at N = 187 is.
#include "observers/cluster_state.h"

#include <cmath>
#include <vector>

#include "approx.h"
#include "engine/chain.h"
#include "runs/replica.h"

using namespace knudsen;
using knudsen::test::approx;
using observers::RodState;
using S = observers::ClusterState;
using G = observers::GasCount;

namespace {

// N = 6 rods in L = 100 d, d = 1: x1 = 95, so a rod is separated beyond a gap of 9.5 and the
// rods right of the gas are packed within a mean deficit of 4.75.
constexpr int kN = 6;
constexpr double kL = 100, kD = 1;

engine::Chain at_rest(const std::vector<double>& centres) {
  engine::Chain chain({static_cast<int>(centres.size()), kL, kD, 0.99, 1.0}, 1);
  chain.init_state(centres, std::vector<double>(centres.size(), 0.0));
  return chain;
}

// Rods 0..gas-1 at the given centres, the others packed against the right wall.
std::vector<double> packed_with(const std::vector<double>& gas_centres) {
  std::vector<double> x(kN);
  for (int i = 0; i < kN; ++i)
    x[i] =
        i < static_cast<int>(gas_centres.size()) ? gas_centres[i] : kL - kD / 2 - (kN - 1 - i) * kD;
  return x;
}

// The state of one sample of `chain`, with the gas count's k of the same sample.
std::pair<RodState, double> state_of(const engine::Chain& chain) {
  G count(chain.size(), kL, kD, 1.0);
  count.sample(chain);
  S state(chain.size(), kL, kD);
  return state.classify(chain, count.k());
}

}  // namespace

TEST_CASE("Each state is read from a configuration built to be in it", "[observers][state]") {
  SECTION("the commuter anywhere in the gas and the rest packed at the wall is one commuter") {
    for (double x : {1.0, 40.0, 93.0}) {
      const auto [s, delta] = state_of(at_rest(packed_with({x})));
      CAPTURE(x, delta);
      CHECK(s == RodState::kOneCommuter);
      CHECK(delta == approx(0.0).margin(1e-12));
    }
  }
  SECTION("two rods far in the gas beside a packed cluster are a gas beside a cluster") {
    const auto [s, delta] = state_of(at_rest(packed_with({10, 40})));
    CHECK(s == RodState::kGasBesideCluster);
  }
  SECTION("a clump at rest in the gas, away from the cluster, is a gas beside a cluster") {
    const auto [s, delta] = state_of(at_rest(packed_with({10, 50, 51})));
    CHECK(s == RodState::kGasBesideCluster);
  }
  SECTION("rods evenly spread over the tube with no wide gap are a dense fluid") {
    // 30 rods in 100 d: free gaps of 70/31 = 2.3 d, below the 7.1 d that separates (x1 = 71).
    std::vector<double> x;
    for (int i = 0; i < 30; ++i) x.push_back((i + 1) * 100.0 / 31);
    const auto chain = at_rest(x);
    G count(30, kL, kD, 1.0);
    count.sample(chain);
    CHECK(count.k() == 1);  // the gas count alone would call it one commuter
    const auto [s, delta] = state_of(chain);
    CAPTURE(delta);
    CHECK(s == RodState::kDenseFluid);
    CHECK(delta > 0.4);  // about half of x1: the mean rod sits mid-tube
  }
  SECTION("rods spread with wide gaps between them are a dilute fluid") {
    const auto [s, delta] = state_of(at_rest({10, 25, 40, 55, 70, 85}));
    CHECK(s == RodState::kDiluteFluid);
  }
  SECTION(
      "the cluster expanded evenly to a mean deficit within the slack is packed, beyond it is "
      "not") {
    // Rods 1..5 with equal gaps g between them (and to the wall): their mean deficit is
    // g (1 + 2 + 3 + 4 + 5) / 5 = 3 g; the slack is 0.05 x1 = 4.75, so g = 1.5 is packed and
    // g = 1.7 not. Both gaps are far below the 9.5 that separates.
    for (double g : {1.5, 1.7}) {
      std::vector<double> x = {10};
      for (int i = 1; i < kN; ++i) x.push_back(kL - kD / 2 - (kN - 1 - i) * (kD + g) - g);
      const auto [s, delta] = state_of(at_rest(x));
      CAPTURE(g, delta);
      CHECK(delta == approx(3 * g / (kL - (kN - 1) * kD)));
      CHECK(s == (g < 1.6 ? RodState::kOneCommuter : RodState::kDenseFluid));
    }
  }
  SECTION("every rod in the gas, none left at the wall, is a dilute fluid") {
    const auto [s, delta] = state_of(at_rest({10, 50.5, 51.5, 52.5, 53.5, 54.5}));
    CHECK(s == RodState::kDiluteFluid);
  }
}

namespace {
constexpr int kW = S::kWindowSamples, kK = S::kPersistWindows;

void add(S& s, RodState state, int samples) {
  for (int j = 0; j < samples; ++j) s.add_sample(state);
}
void windows(S& s, RodState state, int n) {
  add(s, state, n * kW);
}
double end_of(const S& s) {
  return s.samples() * G::kSample;
}
}  // namespace

TEST_CASE("A window is one commuter when at least half of its samples are", "[observers][state]") {
  for (int one : {kW / 2, kW / 2 - 1}) {
    S s(kN, kL, kD);
    for (int w = 0; w < kK; ++w) {
      add(s, RodState::kOneCommuter, one);
      add(s, RodState::kGasBesideCluster, kW - one);
    }
    const auto r = s.record(end_of(s));
    CAPTURE(one);
    REQUIRE(r.passages.size() == 1);
    CHECK(r.passages[0].start == 0);
    CHECK(r.passages[0].one_commuter == (one == kW / 2));
    CHECK(r.time_in[static_cast<int>(RodState::kOneCommuter)] == kK * one * G::kSample);
  }
}

TEST_CASE("The clustering time is the start of the first run of kPersist of one-commuter windows",
          "[observers][state]") {
  S s(kN, kL, kD);
  // A gas for kPersist (a passage to it at 0), a visit of one commuter one window short of
  // kPersist, a window of gas, then one commuter from window 2 kK on.
  windows(s, RodState::kDenseFluid, kK);
  windows(s, RodState::kOneCommuter, kK - 1);
  windows(s, RodState::kGasBesideCluster, 1);
  const double start = 2 * kK * S::kWindow;
  SECTION("before the run has lasted kPersist the time is censored at its start") {
    windows(s, RodState::kOneCommuter, kK - 1);
    add(s, RodState::kOneCommuter, kW - 1);
    const auto r = s.record(end_of(s));
    CHECK_FALSE(r.clustered);
    CHECK(r.clustering == start);
  }
  SECTION("once it has, the time is its start, and the gas before is the first passage") {
    windows(s, RodState::kOneCommuter, kK);
    const auto r = s.record(end_of(s));
    REQUIRE(r.clustered);
    CHECK(r.clustering == start);
    REQUIRE(r.passages.size() == 2);
    CHECK(r.passages[0].start == 0);
    CHECK_FALSE(r.passages[0].one_commuter);
    CHECK(r.passages[1].start == start);
    CHECK_FALSE(r.escaped);
    CHECK(r.escape == r.time);  // not left: the escape is known to come after the record's end
    double total = 0;
    for (double t : r.time_in) total += t;
    CHECK(total == approx(r.time));
    CHECK(r.time_in[static_cast<int>(RodState::kOneCommuter)] == (2 * kK - 1) * S::kWindow);
  }
  SECTION("a run of other windows shorter than kPersist after it is no escape; a long one is") {
    windows(s, RodState::kOneCommuter, kK);
    windows(s, RodState::kGasBesideCluster, kK - 1);
    windows(s, RodState::kOneCommuter, 1);
    CHECK_FALSE(s.record(end_of(s)).escaped);
    const double left = end_of(s);
    windows(s, RodState::kDenseFluid, kK / 2);
    windows(s, RodState::kGasBesideCluster, kK - kK / 2);
    const auto r = s.record(end_of(s));
    REQUIRE(r.escaped);
    CHECK(r.escape == left);
    CHECK(r.passages.size() == 3);
  }
}

TEST_CASE("The packed start clusters at time zero when it holds for kPersist",
          "[observers][state]") {
  S s(kN, kL, kD);
  add(s, RodState::kOneCommuter, kK * kW + 7);
  const auto r = s.record(end_of(s) + 0.25);
  CHECK(r.clustered);
  CHECK(r.clustering == 0);
  CHECK(r.time == approx(end_of(s) + 0.25));
  CHECK(r.time_in[0] == approx(r.time));  // the tail after the last sample in its state
}

TEST_CASE("A state saved and loaded mid-window continues to the same record",
          "[observers][state][checkpoint]") {
  S a(kN, kL, kD);
  windows(a, RodState::kDenseFluid, 3);
  add(a, RodState::kOneCommuter, kK * kW / 2 + 11);
  StateWriter w;
  a.save(w);
  S b(kN, kL, kD);
  StateReader in(w.bytes());
  b.load(in);
  CHECK(in.at_end());
  for (auto* c : {&a, &b}) windows(*c, RodState::kOneCommuter, kK);
  const auto ra = a.record(end_of(a)), rb = b.record(end_of(b));
  CHECK(ra.clustered);
  CHECK(rb.clustered == ra.clustered);
  CHECK(rb.clustering == ra.clustering);
  CHECK(rb.time_in == ra.time_in);
  CHECK(rb.passages.size() == ra.passages.size());
  SECTION("a state of another N is refused") {
    S one(1, kL, kD);
    StateReader again(w.bytes());
    CHECK_THROWS_AS(one.load(again), CorruptState);
  }
}

TEST_CASE("A dense homogeneous gas at N = 567, N epsilon = 0.1 is never one commuter",
          "[observers][state][physics]") {
  runs::MdConfig c;
  const double e = std::sqrt(1 - 0.1 / 567);
  c.system = {567, 1000.0, 1.0, e, 1.0};
  c.init = "homogeneous";
  c.duration = 10 * c.system.t0();
  c.seed = 5;
  c.bin = 10;
  const auto r = runs::run_md(c);
  const auto st = r.recorder.state.record(r.recorder.profile.averaged_time() / c.system.t0());
  const auto gas = r.recorder.gas.record(r.recorder.profile.averaged_time());
  CAPTURE(st.time_in, st.last_delta, gas.time_at_k);
  CHECK(r.recorder.state.samples() == static_cast<std::int64_t>(10 / G::kSample));
  // The gas count sees no gas rod in it, so k = 1 alone would call it one commuter ...
  CHECK(gas.time_at_k[G::bin(1)] == approx(st.time));
  // ... but its rods lie about half of x1 from their packed places.
  CHECK(st.time_in[static_cast<int>(RodState::kOneCommuter)] == 0);
  CHECK(st.time_in[static_cast<int>(RodState::kDenseFluid)] == approx(st.time));
  CHECK(st.last_delta > 0.3);
  CHECK_FALSE(st.clustered);
}

TEST_CASE("The packed start at N = 187, e = 0.9999 is one commuter and clusters at once",
          "[observers][state][physics]") {
  runs::MdConfig c;
  c.system = {187, 1000.0, 1.0, 0.9999, 1.0};
  c.duration = (S::kPersist + S::kWindow) * c.system.t0();
  c.seed = 3;
  c.bin = 10;
  const auto r = runs::run_md(c);
  const auto st = r.recorder.state.record(r.recorder.profile.averaged_time() / c.system.t0());
  CAPTURE(st.time_in, st.last_delta, st.passages.size());
  CHECK(st.clustered);
  CHECK(st.clustering == 0);
  CHECK(st.time_in[static_cast<int>(RodState::kOneCommuter)] == approx(st.time));
  // The release's mean deficit, 4.6 d of x1 = 814 d, is a ninth of the slack.
  CHECK(st.last_delta < S::kSlack / 3);
}
