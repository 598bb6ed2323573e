#include "models/hybrid_model.h"

#include <cmath>

#include "approx.h"

using knudsen::test::approx;
using namespace knudsen::models;

TEST_CASE("The hybrid profile holds N particles: one in the gas, N - 1 close packed", "[hybrid]") {
  for (long long N : {1LL, 2LL, 187LL, 567LL}) {
    const auto h = hybrid_profile(N, 1000, 1.0, 101);
    CAPTURE(N);
    CHECK(h.x1 == approx(1000.0 - (N - 1)));
    CHECK(h.n_dilute * h.x1 + 1.0 * (1000 - h.x1) == approx(static_cast<double>(N)));
    CHECK(h.x.front() == 0.0);
    CHECK(h.x.back() == approx(N > 1 ? 1000.0 : h.x1));
    for (size_t i = 0; i < h.x.size(); ++i) {
      CHECK(h.n[i] == (h.T[i] > 0 ? h.n_dilute : 1.0));
    }
  }
}

TEST_CASE("The plateau temperatures of footnote 27 agree to leading order in 1 - e", "[hybrid]") {
  const double e = 0.9999;
  CHECK(plateau_temperature(Plateau::Wall, 567, e) == 1.0);
  const double full = plateau_temperature(Plateau::Footnote, 567, e);
  const double lead = plateau_temperature(Plateau::Leading, 567, e);
  CHECK(lead == approx(1 - 566 * 1e-4, 1e-12));
  CHECK(full == approx(std::pow(1 - 0.5e-4, 2 * 566), 1e-12));
  CHECK(std::fabs(full - lead) < 566 * 566 * 1e-8);  // second order
  CHECK(1 - full == approx(0.055, 0.05));            // the paper's "approximately 5%"
  CHECK(plateau_temperature(Plateau::Footnote, 1, e) == 1.0);
}
