// Pins the bits of short runs: their profiles, trace and counters are folded into one 64-bit
// fingerprint each, compared with the value the engine gave when the test was written. Any
// change of the order of events (a queue breaking ties otherwise, a different rounding of an
// event time) or of the order in which the observer adds its sums changes the fingerprint, so a
// speed-up that claims to leave the dynamics alone is checked to the last bit. A deliberate
// change of the dynamics must update the pinned values and say why in its commit. (Re-pinned
// when the profile took its in-bin flights through per-rod running sums: the same sums
// re-associated, tests/observers/exact_profile_test.cpp; the dynamics kept its bits.)
#include <cstdint>
#include <cstring>
#include <ios>

#include "approx.h"
#include "engine/chain.h"
#include "observers/recorder.h"

using namespace knudsen;

namespace {

// FNV-1a over the bytes of the values given.
struct Fingerprint {
  std::uint64_t h = 0xcbf29ce484222325ull;
  void add(double x) {
    std::uint64_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    for (int i = 0; i < 8; ++i) {
      h ^= (bits >> (8 * i)) & 0xff;
      h *= 0x100000001b3ull;
    }
  }
  void add(std::uint64_t n) { add(static_cast<double>(n)); }
};

struct Pinned {
  int N;
  double e, tc, duration;  // duration in t0, after a transient of 100 t0 from a cluster start
  std::uint64_t fingerprint;
};

// The recorder is observed as a whole (the engine's full event loop only) or, as a production
// run observes it, through Recorder::Observing (the engine's inline path too, Chain::run_inline).
enum class Loop { kFull, kInline };
static_assert(
    requires(observers::Recorder::Observing<observers::kProfile | observers::kExchange> o) {
      o.inline_flight(0, 0.0);
    });

std::uint64_t fingerprint_of(const Pinned& p, Loop loop) {
  const engine::System sys{p.N, 1000.0, 1.0, p.e, 1.0};
  engine::Chain chain(sys, 7);
  chain.set_tc(p.tc * sys.t0());
  chain.init_cluster();
  engine::NullObserver none;
  const double start = 100 * sys.t0(), end = start + p.duration * sys.t0();
  chain.run_until(start, none);
  chain.flush(none);
  observers::Recorder rec(sys.L, 1.0, (end - start) / 64, (end - start) / 256, start);
  if (loop == Loop::kFull) {
    chain.run_until(end, rec);
  } else {
    observers::Recorder::Observing<observers::kProfile | observers::kExchange> observing{rec};
    chain.run_until(end, observing);
  }
  Fingerprint f;
  const auto& prof = rec.profile;
  for (int b = 0; b < prof.batch_count(); ++b)
    for (int k = 0; k < prof.bins(); ++k) {
      const observers::BinSums& s = prof.batch(b, k);
      for (double x : {s.time, s.vel, s.vel2, s.exchange}) f.add(x);
    }
  for (double x : rec.trace_x_cm) f.add(x);
  const engine::Counters& c = chain.counters();
  for (std::uint64_t n : {c.collisions, c.hot_wall_hits, c.right_wall_hits, c.elastic_by_tc})
    f.add(n);
  f.add(static_cast<double>(c.energy_injected));
  f.add(static_cast<double>(c.energy_dissipated));
  f.add(chain.time());
  return f.h;
}

}  // namespace

TEST_CASE("Short runs give the pinned bits: the order of events and of the sums is unchanged",
          "[engine]") {
  // A dilute small system, the paper's N = 187 and N = 567 (a dense cluster, many exact ties of
  // event times after the cluster start), and the TC model.
  const Pinned runs[] = {
      {20, 0.99, 0, 20000, 0x3db9564d958f2beaull},
      {187, 0.9999, 0, 2000, 0x8ea441fef429f763ull},
      {567, 0.9999, 0, 100, 0x1b78806d9013074eull},
      {187, 0.99, 1e-5, 200, 0xf167ddf7a75ff63dull},
  };
  for (const Pinned& p : runs) {
    for (const Loop loop : {Loop::kFull, Loop::kInline}) {
      const std::uint64_t got = fingerprint_of(p, loop);
      INFO("N = " << p.N << (loop == Loop::kFull ? ", full loop" : ", inline path")
                  << ": fingerprint 0x" << std::hex << got << ", pinned 0x" << p.fingerprint);
      CHECK(got == p.fingerprint);
    }
  }
}
