// Inelastic collapse (N(1 - e^2) >> 1): the watchdog stops it, the TC model prevents it.
#include <chrono>
#include <limits>
#include <string>

#include "approx.h"
#include "chain_invariants.h"
#include "engine/chain.h"

using namespace knudsen::engine;
using knudsen::test::check_energy_budget;
using knudsen::test::check_ordering;

namespace {

// The case: N = 187, e = 0.9 (N(1 - e^2) = 35.5), homogeneous start.
const System kCollapsing{187, 1000.0, 1.0, 0.9, 1.0};

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

TEST_CASE(
    "A collapsing chain is stopped within seconds with a message naming N epsilon and the remedy",
    "[engine][collapse]") {
  for (bool cluster : {false, true}) {
    CAPTURE(cluster);
    Chain chain(kCollapsing, 1);
    cluster ? chain.init_cluster() : chain.init_homogeneous();
    NullObserver none;
    const auto start = std::chrono::steady_clock::now();
    std::string message;
    try {
      chain.run_until(100 * kCollapsing.t0(), none);
    } catch (const InelasticCollapse& e) {
      message = e.what();
    }
    const double wall = seconds_since(start);
    CAPTURE(message, wall, chain.time(), chain.counters().collisions);
    REQUIRE(!message.empty());
    CHECK(message.find("N(1-e^2) = 35.5") != std::string::npos);
    CHECK(message.find("--tc") != std::string::npos);
    CHECK(message.find("e > 0.997") != std::string::npos);
    // The stall is caught after 2^24 collisions without progress, not after minutes.
    CHECK(chain.counters().collisions < 100000000);
    CHECK(wall < 60);
    check_ordering(chain);
  }
}

TEST_CASE("With the TC model the same chain runs through, and the energy budget holds",
          "[engine][collapse]") {
  Chain chain(kCollapsing, 1);
  chain.set_tc(1e-6 * kCollapsing.t0());
  chain.init_homogeneous();
  const double ke0 = chain.kinetic_energy();
  NullObserver none;
  REQUIRE_NOTHROW(chain.run_until(100 * kCollapsing.t0(), none));
  const auto& c = chain.counters();
  CAPTURE(c.collisions, c.elastic_by_tc);
  CHECK(chain.time() == 100 * kCollapsing.t0());
  CHECK(c.elastic_by_tc > 0);
  CHECK(c.elastic_by_tc < c.collisions);
  check_ordering(chain);
  check_energy_budget(chain, ke0);
}

TEST_CASE("A TC time shorter than every interval between collisions changes no bit",
          "[engine][collapse]") {
  const System sys{20, 1000.0, 1.0, 0.99, 1.0};
  Chain plain(sys, 7), tc(sys, 7);
  tc.set_tc(1e-300);
  plain.init_homogeneous();
  tc.init_homogeneous();
  NullObserver none;
  plain.run_events(2000000, 1e300, none);
  tc.run_events(2000000, 1e300, none);
  CHECK(tc.counters().elastic_by_tc == 0);
  CHECK(tc.time() == plain.time());
  for (int i = 0; i < sys.N; ++i) {
    CAPTURE(i);
    CHECK(tc.velocity(i) == plain.velocity(i));
    CHECK(tc.centre(i) == plain.centre(i));
  }
}

TEST_CASE("A negative or infinite TC time is refused", "[engine][collapse]") {
  Chain chain(kCollapsing, 1);
  CHECK_THROWS_AS(chain.set_tc(-1), knudsen::UsageError);
  CHECK_THROWS_AS(chain.set_tc(std::numeric_limits<double>::infinity()), knudsen::UsageError);
}
