// A chain and its recorder saved mid-run and loaded into fresh objects continue bit-identically.
#include <string>

#include "approx.h"
#include "engine/chain.h"
#include "observers/recorder.h"

using namespace knudsen;

namespace {

struct Run {
  engine::Chain chain;
  observers::Recorder rec;
  Run(const engine::System& sys, std::uint64_t seed, double tc)
      : chain(sys, seed), rec(sys.L, sys.d, 50 * sys.t0() / 1024, 50 * sys.t0() / 4096, 0.0) {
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
