// The distributions of recorded expansions and the shares of the window's density and of S they
// carry, on records with known answers.
#include "runs/expansion_statistics.h"

#include <cmath>

#include "approx.h"

using namespace knudsen;
using knudsen::test::approx;

namespace {
// 100 batches of length 2; window occupation 1 and S 5 a batch, except 3 and 8 in batches 40-49,
// where a deep expansion (depth 0.7) lies exactly; a shallow one (0.2) in batches 10-14.
runs::ReplicaRecord record() {
  runs::ReplicaRecord r;
  r.batch_length = 2;
  r.averaged_time = 200;
  for (int b = 0; b < 100; ++b) {
    const bool deep = b >= 40 && b < 50;
    r.series.window_time.push_back(deep ? 3 : 1);
    r.series.spread.push_back(deep ? 8 : 5);
  }
  r.expansions = observers::digest_expansions(
      {{20.0, 10.0, 0.2, 1.0, 0.5, 19.0}, {80.0, 20.0, 0.7, 5.0, 0.01, 70.0}}, 1e4, r.batch_length,
      100, r.averaged_time);
  return r;
}
}  // namespace

TEST_CASE("A deep expansion carries the share of the density its batches hold", "[runs]") {
  const auto c = runs::carried_share({record()}, 0.5);
  CHECK(c.expansions == 1);
  CHECK(c.time == approx(0.1));
  CHECK(c.density == approx(30.0 / 120));
  CHECK(c.spread == approx(80.0 / 530));
  // Both expansions: 15 batches.
  const auto all = runs::carried_share({record()}, 0.1);
  CHECK(all.expansions == 2);
  CHECK(all.time == approx(0.15));
  CHECK(all.density == approx(35.0 / 120));
}

TEST_CASE("Survival functions start at one and fall by one over the sample each value", "[runs]") {
  const auto s = runs::survival({3.0, 1.0, 2.0, 4.0});
  REQUIRE(s.x.size() == 4);
  CHECK(s.x.front() == 1.0);
  CHECK(s.x.back() == 4.0);
  CHECK(s.p.front() == approx(1.0));
  CHECK(s.p.back() == approx(0.25));
}

TEST_CASE("Waiting times run from start to start within a replica, and open ones have no duration",
          "[runs]") {
  auto a = record(), b = record();
  b.expansions = observers::digest_expansions(
      {{20.0, 10.0, 0.2, 1.0, 0.5, 19.0}, {80.0, NAN, 0.7, 5.0, 0.01, 70.0}}, 1e4, b.batch_length,
      100, b.averaged_time);  // the second still open at the end
  const auto st = runs::expansion_statistics({a, b});
  CHECK(st.count == 4);
  CHECK(st.open == 1);
  CHECK(st.duration.x.size() == 3);
  // One gap per replica (60), none across replicas.
  REQUIRE(st.waiting.x.size() == 2);
  CHECK(st.waiting.x.front() == approx(60.0));
  CHECK(st.mean_waiting == approx(400.0 / 4));
}
