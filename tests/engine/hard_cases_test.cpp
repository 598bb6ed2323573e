// The engine at the edges of its domain: close packing, e -> 1, one and two rods, point
// particles, and a run of 5e8 collisions. Each runs with the production observer and ends with
// the invariants: ordering, bounds, the energy budget, and the occupation of the profile (the
// time integrals of the number of rods over the bins add up to N times the averaged time).
#include <string>

#include "approx.h"
#include "chain_invariants.h"
#include "engine/chain.h"
#include "observers/recorder.h"

using namespace knudsen;
using engine::Chain;
using engine::System;
using knudsen::test::approx;
using knudsen::test::check_energy_budget;
using knudsen::test::check_ordering;

namespace {

struct Outcome {
  double smallest_contact, averaged_time, occupation;
  std::uint64_t collisions;
};

// Runs `events` events unobserved (at most), then `duration` time units with a Recorder whose
// bins are `bin` wide, checking the invariants every `check_every` events.
Outcome run_checked(const System& sys, const std::string& init, std::uint64_t events,
                    double duration, double bin, std::uint64_t check_every = 10000000) {
  CAPTURE(sys.N, sys.L, sys.d, sys.e, init, events, duration);
  Chain chain(sys, 42);
  init == "cluster" ? chain.init_cluster() : chain.init_homogeneous();
  const double ke0 = chain.kinetic_energy();
  engine::NullObserver none;
  Outcome out{sys.L, 0, 0, 0};
  for (std::uint64_t done = 0; done < events;) {
    const std::uint64_t n = chain.run_events(std::min(check_every, events - done), 1e300, none);
    if (n == 0) break;
    done += n;
    out.smallest_contact = std::min(out.smallest_contact, check_ordering(chain));
    check_energy_budget(chain, ke0);
  }
  chain.flush(none);
  const double start = chain.time();
  observers::Recorder rec(sys.L, bin, duration / 64, duration / 64, start);
  chain.run_until(rec.batch_end(64), rec);
  out.smallest_contact = std::min(out.smallest_contact, check_ordering(chain));
  check_energy_budget(chain, ke0);
  out.averaged_time = rec.profile.averaged_time();
  for (int k = 0; k < rec.profile.bins(); ++k) out.occupation += rec.profile.total(k).time;
  out.collisions = chain.counters().collisions;
  CHECK(rec.profile.batch_count() == 64);
  CHECK(out.averaged_time == approx(duration));
  CHECK(out.occupation == approx(sys.N * out.averaged_time, 1e-9));
  CHECK(rec.trace_t.size() == (sys.N > 1 ? 65u : 0u));  // both ends of the interval
  return out;
}

}  // namespace

TEST_CASE("A close-packed chain of 990 rods in L = 1000 keeps its order and its energy budget",
          "[engine][hard]") {
  // Free length 10 d for 990 rods: the mean gap is 0.01 d, and far less in the cluster.
  const System sys{990, 1000.0, 1.0, 0.9999, 1.0};
  const Outcome o = run_checked(sys, "homogeneous", 20000000, 20, 1.0);
  INFO("smallest contact distance " << o.smallest_contact);
  CHECK(o.smallest_contact > -1e-9);
}

TEST_CASE("An impact on a close-packed cluster of 990 rods is resolved, not taken for a collapse",
          "[engine][hard][long]") {
  // All gaps exactly zero: the hot rod's impact is resolved by ~1.4e8 collisions at one instant
  // (N(1 - e^2) = 0.2 < 1, so the collapse watchdog must allow that stall).
  const System sys{990, 1000.0, 1.0, 0.9999, 1.0};
  Chain chain(sys, 3);
  chain.init_cluster();
  const double ke0 = chain.kinetic_energy();
  engine::NullObserver none;
  REQUIRE_NOTHROW(chain.run_until(sys.t0(), none));
  CHECK(chain.counters().collisions > 100000000);
  check_ordering(chain);
  check_energy_budget(chain, ke0);
}

TEST_CASE("A nearly elastic chain (e = 1 - 1e-9) dissipates what the budget says",
          "[engine][hard]") {
  const System sys{187, 1000.0, 1.0, 1.0 - 1e-9, 1.0};
  for (const std::string init : {"cluster", "homogeneous"}) {
    const Outcome o = run_checked(sys, init, 10000000, 1e5, 1.0);
    CHECK(o.smallest_contact > -1e-9);
  }
}

TEST_CASE("One rod alone: no collisions, only the walls", "[engine][hard]") {
  for (double d : {1.0, 0.0}) {
    const System sys{1, 10.0, d, 0.5, 1.0};
    const Outcome o = run_checked(sys, "cluster", 100000, 1e5, 0.5);
    CHECK(o.collisions == 0);
  }
}

TEST_CASE("Two rods: the smallest chain with collisions", "[engine][hard]") {
  for (double e : {0.5, 0.9, 1.0}) {
    const System sys{2, 10.0, 1.0, e, 1.0};
    CAPTURE(e);
    const Outcome o = run_checked(sys, "homogeneous", 1000000, 1e5, 0.5);
    CHECK(o.collisions > 1000);
  }
}

TEST_CASE("Point particles (d = 0) in a chain", "[engine][hard]") {
  for (const std::string init : {"cluster", "homogeneous"}) {
    const System sys{50, 1000.0, 0.0, 0.999, 1.0};
    run_checked(sys, init, 5000000, 1e6, 1.0);
  }
}

// 5e8 events, some 1.4e6 t0 of the steady state (about 360 collisions per t0), many times its
// slowest relaxation; the longest test of make test (about 40 s), so cut from 1e9 to keep it
// within its time.
TEST_CASE("5e8 events in the paper's steady state keep every invariant", "[engine][hard][long]") {
  const System sys{187, 1000.0, 1.0, 0.9999, 1.0};
  const Outcome o = run_checked(sys, "cluster", 500000000, 1e5, 1.0, 100000000);
  INFO("smallest contact distance " << o.smallest_contact);
  CHECK(o.collisions > 495000000);  // the other events are wall hits
  CHECK(o.smallest_contact > -1e-9);
}
