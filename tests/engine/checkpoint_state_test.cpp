// A chain and its recorder (expansions and gas count included) saved mid-run and loaded into fresh
// objects continue bit-identically.
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <utility>

#include "approx.h"
#include "engine/chain.h"
#include "observers/recorder.h"

using namespace knudsen;

namespace {

struct Run {
  engine::Chain chain;
  observers::Recorder rec;
  Run(const engine::System& sys, std::uint64_t seed, double tc)
      : chain(sys, seed),
        rec(sys.L, sys.d, 50 * sys.t0() / 1024, 50 * sys.t0() / 4096, 0.0, 0.0,
            observers::ExpansionRecorder(sys.N, sys.L, sys.d, sys.T0, 1e3 * sys.t0(),
                                         50 * sys.t0() / 1024),
            observers::GasCount(sys.N, sys.L, sys.d, sys.T0)) {
    chain.set_tc(tc);
  }
  std::string state() const {
    StateWriter w;
    chain.save(w);
    rec.save(w);
    return w.bytes();
  }
};

}  // namespace

TEST_CASE("A saved and loaded run continues bit-identically", "[engine][checkpoint]") {
  for (auto [N, e, tc] :
       {std::tuple{187, 0.9999, 0.0}, std::tuple{187, 0.9, 1.0}, std::tuple{1, 0.5, 0.0}}) {
    const engine::System sys{N, 1000.0, 1.0, e, 1.0};
    CAPTURE(N, e, tc);
    Run a(sys, 11, tc);
    a.chain.init_homogeneous();
    a.chain.run_until(7.3 * sys.t0(), a.rec);
    const std::string saved = a.state();

    Run b(sys, 999, tc);  // another seed: everything must come from the state
    StateReader r(saved);
    b.chain.load(r);
    b.rec.load(r);
    CHECK(r.at_end());
    CHECK(b.state() == saved);
    CHECK(b.chain.fingerprint() == a.chain.fingerprint());

    for (Run* x : {&a, &b}) x->chain.run_until(x->rec.batch_end(1024), x->rec);
    CHECK(a.chain.counters().collisions == b.chain.counters().collisions);
    CHECK(a.rec.profile.batch_count() == 1024);
    CHECK(a.state() == b.state());
  }
}

TEST_CASE("A state that ends early or has other sizes is refused, not read past its end",
          "[engine][checkpoint]") {
  const engine::System sys{10, 100.0, 1.0, 0.99, 1.0};
  Run a(sys, 1, 0);
  a.chain.init_homogeneous();
  a.chain.run_until(sys.t0(), a.rec);
  const std::string saved = a.state();
  SECTION("a truncated state") {
    for (std::size_t cut : {std::size_t{0}, std::size_t{7}, saved.size() / 2, saved.size() - 1}) {
      CAPTURE(cut);
      Run b(sys, 1, 0);
      StateReader r(std::string_view(saved).substr(0, cut));
      CHECK_THROWS_AS((b.chain.load(r), b.rec.load(r)), CorruptState);
    }
  }
  SECTION("a state of another number of rods") {
    Run b({11, 100.0, 1.0, 0.99, 1.0}, 1, 0);
    StateReader r(saved);
    CHECK_THROWS_AS(b.chain.load(r), CorruptState);
  }
}

TEST_CASE("A state that could not have been saved is refused, not run", "[engine][checkpoint]") {
  // Layout of Chain::save: N (u64), base, now, then each vector as its length and its values;
  // y_ comes first, then t_, v_ and the gaps.
  const engine::System sys{10, 100.0, 1.0, 0.99, 1.0};
  Run a(sys, 1, 0);
  a.chain.init_homogeneous();
  a.chain.run_until(sys.t0(), a.rec);
  const std::string saved = a.state();
  auto patched = [&](std::size_t offset, double value) {
    std::string s = saved;
    std::memcpy(s.data() + offset, &value, sizeof value);
    return s;
  };
  const std::size_t y0 = 4 * 8, t0 = y0 + 8 * 10 + 8, v0 = t0 + 8 * 10 + 8, g0 = v0 + 8 * 10 + 8;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (auto [what, bytes] : {std::pair{"a NaN position", patched(y0, nan)},
                             std::pair{"an infinite velocity", patched(v0 + 8, HUGE_VAL)},
                             std::pair{"a rod's last event in the future", patched(t0, 1e9)},
                             std::pair{"a negative gap", patched(g0 + 8, -1.0)},
                             std::pair{"a clock far beyond its epoch", patched(16, 1e12)}}) {
    CAPTURE(what);
    Run b(sys, 1, 0);
    StateReader r(bytes);
    CHECK_THROWS_AS(b.chain.load(r), CorruptState);
  }
  Run c(sys, 1, 0);
  StateReader r(saved);
  CHECK_NOTHROW(c.chain.load(r));
}
