// The pipeline's measures on profiles whose answers are known by construction.
#include "analysis/measures.h"

#include <cmath>

#include "approx.h"

using knudsen::test::approx;
namespace pl = knudsen::analysis;

namespace {

// The hybrid model's profile as MD bins: the commuter spread over [0, x1), a packed cluster after.
pl::MdResult packed_md(int N, double L) {
  pl::MdResult m;
  m.sys = {N, L, 1.0, 0.9999, 1.0};
  m.bin = 1;
  const double x1 = m.sys.x1_packed();
  for (int k = 0; k < static_cast<int>(L); ++k) {
    m.x.push_back(k + 0.5);
    m.n.push_back(k + 0.5 < x1 ? 1 / x1 : 1.0);
    m.n_err.push_back(0);
  }
  return m;
}

}  // namespace

TEST_CASE("A packed cluster with one commuter has the right mass", "[analysis]") {
  const pl::MdResult m = packed_md(187, 1000);
  SECTION("the binned density integrates to N") {
    CHECK(pl::md_mass(m).value == approx(187, 1e-12));
  }
  SECTION("the dilute window sees the commuter density 1/(L/d - (N-1))") {
    const auto n = pl::window_mean(m.x, m.n, m.n_err, pl::dilute_window(m.sys));
    CHECK(n.value == approx(pl::commuter_density(m.sys), 1e-12));
  }
}

TEST_CASE("Footnote 27's temperature is the regained speed ratio", "[analysis]") {
  const pl::System s{567, 1000, 1, 0.9999, 1};
  SECTION("it is about 1 - (N-1)(1-e) for small (N-1)(1-e)") {
    CHECK(pl::footnote27_temperature(s) == approx(1 - 566 * 1e-4, 2e-3));
  }
  SECTION("its ambiguity is second order in 1 - a") {
    const double a = pl::footnote27_temperature(s);
    CHECK(pl::footnote27_ambiguity(s) == approx((1 - a) * (1 - a) / 2, 1e-12));
  }
}

TEST_CASE("The widths of the transition are the 10-90 % distances of its two halves",
          "[analysis]") {
  // A logistic rise of scale a from the dilute density to 1 has a 10-90 % width of 2 a ln 9; a
  // logistic fall of the temperature from 1 to 0 the same. Fine bins keep the interpolation's
  // error below a hundredth of a diameter.
  const double a = 4.0, x0 = 800.0, nd = 1.0 / 813;
  std::vector<double> x, n, T;
  for (double xi = 0.05; xi < 1000; xi += 0.1) {
    x.push_back(xi);
    const double s = 1 / (1 + std::exp(-(xi - x0) / a));
    n.push_back(nd + (1 - nd) * s);
    T.push_back(1 - s);
  }
  const pl::Window dilute{2, 80};
  const pl::Window rise = pl::rise_region(x, n, dilute), fall = pl::fall_region(x, T, dilute);
  CAPTURE(rise.lo, rise.hi, fall.lo, fall.hi);
  CHECK(rise.hi - rise.lo == approx(2 * a * std::log(9.0), 0, 0.01));
  CHECK(0.5 * (rise.lo + rise.hi) == approx(x0, 0, 0.01));
  CHECK(fall.hi - fall.lo == approx(2 * a * std::log(9.0), 0, 0.01));
  SECTION("a profile that never rises has no region") {
    const pl::Window flat = pl::rise_region(x, std::vector<double>(x.size(), nd), dilute);
    CHECK(std::isnan(flat.lo));
  }
}
