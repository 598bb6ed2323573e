#include "engine/chain.h"

#include <cmath>

#include "approx.h"
#include "chain_invariants.h"

using namespace knudsen::engine;
using knudsen::test::approx;
using knudsen::test::check_energy_budget;
using knudsen::test::check_ordering;

TEST_CASE("A close-packed cluster keeps its order through 1e8 collisions", "[engine][long]") {
  // N = 900 rods in L = 1000 d: the cluster's gaps fall far below 1e-6 d.
  System sys{900, 1000.0, 1.0, 0.9999, 1.0};
  Chain chain(sys, 3);
  chain.init_cluster();
  const double ke0 = chain.kinetic_energy();
  NullObserver none;
  double smallest_gap = sys.L;
  while (chain.counters().collisions < 100000000) {
    chain.run_events(10000000, 1e300, none);
    smallest_gap = std::min(smallest_gap, check_ordering(chain));
    check_energy_budget(chain, ke0);
  }
  INFO("smallest contact distance seen " << smallest_gap << ", time " << chain.time());
  CHECK(smallest_gap > -1e-9);
  CHECK(chain.time() > 0);
}

TEST_CASE("A single rod bounces between the walls", "[engine]") {
  System sys{1, 10.0, 1.0, 0.5, 1.0};
  Chain chain(sys, 9);
  chain.init_cluster();
  NullObserver none;
  chain.run_until(1e5, none);
  CHECK(chain.counters().collisions == 0);
  CHECK(chain.counters().hot_wall_hits > 1000);
  // Each round trip is one hit on each wall.
  CHECK(std::abs(static_cast<long long>(chain.counters().hot_wall_hits) -
                 static_cast<long long>(chain.counters().right_wall_hits)) <= 1);
  check_ordering(chain);
}

TEST_CASE("Rods at rest stay at rest: no event is ever scheduled", "[engine]") {
  System sys{5, 10.0, 1.0, 0.9, 1.0};
  Chain chain(sys, 1);
  chain.init_state({1.0, 3.0, 5.0, 7.0, 9.0}, {0, 0, 0, 0, 0});
  NullObserver none;
  chain.run_until(1e6, none);
  CHECK(chain.counters().collisions + chain.counters().hot_wall_hits == 0);
  CHECK(chain.centre(2) == approx(5.0));
  CHECK(chain.time() == 1e6);
}

TEST_CASE("Point particles (d = 0) and rods near close packing keep the energy budget",
          "[engine]") {
  for (auto [N, L, d, e] :
       {std::tuple{20, 1000.0, 0.0, 0.99}, std::tuple{2, 10.0, 1.0, 0.9},
        std::tuple{99, 100.0, 1.0, 0.99999}, std::tuple{50, 1000.0, 1.0, 1.0 - 1e-9}}) {
    System sys{N, L, d, e, 1.0};
    Chain chain(sys, 17);
    chain.init_homogeneous();
    const double ke0 = chain.kinetic_energy();
    NullObserver none;
    chain.run_events(2000000, 1e300, none);
    CAPTURE(N, L, d, e, chain.time());
    check_ordering(chain);
    check_energy_budget(chain, ke0);
  }
}

TEST_CASE("An elastic collision sequence conserves kinetic energy without a wall", "[engine]") {
  // Two rods in the middle, approaching; the walls are out of reach during the run.
  System sys{2, 100.0, 1.0, 1.0, 1.0};
  Chain chain(sys, 5);
  chain.init_state({40.0, 60.0}, {1.0, -0.5});
  NullObserver none;
  chain.run_until(20.0, none);
  CHECK(chain.counters().collisions == 1);
  CHECK(chain.velocity(0) == -0.5);
  CHECK(chain.velocity(1) == 1.0);
  // Contact at t = (60 - 40 - 1) / 1.5; then each flies with the other's velocity.
  const double tc = 19.0 / 1.5;
  CHECK(chain.centre(0) == approx(40.0 + tc - 0.5 * (20.0 - tc), 1e-12));
}

namespace {
// NullObserver without the inline path: every event through the full loop.
struct FullLoopOnly : NullObserver {
  bool inline_flight(int, double) const = delete;
};
template <class O>
constexpr bool kHasInlinePath = requires(O o) {
  o.inline_flight(0, 0.0);
};
static_assert(kHasInlinePath<NullObserver> && !kHasInlinePath<FullLoopOnly>);
}  // namespace

TEST_CASE("A run cut into pieces of a few events each has the bits of one run", "[engine]") {
  // The inline loop (Chain::run_inline) stops at the end of each piece, at every wall and before
  // each collapse-watch check, and the full loop takes over: wherever a piece ends, the state
  // must be the one a single run reaches after as many events, and the one the full loop alone
  // reaches. Pieces of 1 to 7 events, with and without the TC model, and past a watch check
  // (every 2^20 collisions).
  for (const double tc : {0.0, 1e-6}) {
    const System sys{187, 1000.0, 1.0, 0.9999, 1.0};
    Chain whole(sys, 5), pieces(sys, 5), full(sys, 5);
    for (Chain* c : {&whole, &pieces, &full}) {
      c->set_tc(tc * sys.t0());
      c->init_cluster();
    }
    NullObserver none;
    FullLoopOnly full_loop;
    constexpr std::uint64_t kEvents = (std::uint64_t{1} << 20) + 300000;
    REQUIRE(whole.run_events(kEvents, 1e300, none) == kEvents);
    REQUIRE(full.run_events(kEvents, 1e300, full_loop) == kEvents);
    std::uint64_t done = 0;
    for (std::uint64_t piece = 1; done < kEvents; piece = piece % 7 + 1) {
      // Long pieces most of the way, then short ones across the watch's check.
      const std::uint64_t n =
          std::min(kEvents - done, done + 200000 < (std::uint64_t{1} << 20) ? 100000 : piece);
      REQUIRE(pieces.run_events(n, 1e300, none) == n);
      done += n;
    }
    INFO("tc = " << tc << ": collisions " << whole.counters().collisions << ", "
                 << pieces.counters().collisions << " and " << full.counters().collisions);
    CHECK(whole.counters().collisions > (std::uint64_t{1} << 20));
    CHECK(pieces.fingerprint() == whole.fingerprint());
    CHECK(full.fingerprint() == whole.fingerprint());
  }
}
