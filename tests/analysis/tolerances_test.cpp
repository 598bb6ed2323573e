// The interval each shared quantity is allowed, against the paper's own numbers: a band that the
// paper's stated number fails, for its own claim, is wrong.
#include "analysis/tolerances.h"

#include "analysis/measures.h"
#include "approx.h"

using knudsen::test::approx;
namespace pl = knudsen::analysis;

namespace {
pl::System system_of(int N, double e) {
  return {N, 1000.0, 1.0, e, 1.0};
}
}  // namespace

TEST_CASE("Footnote 27's 5 % energy loss allows the footnote's own numbers", "[analysis][claims]") {
  const pl::System s = system_of(567, 0.9999);  // Fig. 7's parameters, as footnote 27 says
  const pl::Band b = pl::energy_loss_band(s);
  CAPTURE(b.lo, b.hi);
  CHECK(b.contains(0.05));                               // "approximately 5%"
  CHECK(b.contains((s.N - 1) * (1 - s.e)));              // (N - 1)(1 - e) = 5.66 %
  CHECK(b.contains(1 - pl::footnote27_temperature(s)));  // the exponential form, 5.50 %
  CHECK(b.contains(0.046));                              // one significant digit: [4.5, 5.5] %
  CHECK_FALSE(b.contains(0.04));
  CHECK_FALSE(b.contains(0.07));
  CHECK(b.source == pl::ToleranceSource::PaperNumber);
  CHECK(b.why.find("approximately 5%") != std::string::npos);
}

TEST_CASE("Footnote 27's plateau band holds both of its forms", "[analysis][claims]") {
  for (const auto& s : {system_of(567, 0.9999), system_of(187, 0.9999), system_of(187, 0.999)}) {
    const pl::Band b = pl::footnote27_band(s);
    CAPTURE(s.N, s.e, b.lo, b.hi);
    CHECK(b.contains(1 - (s.N - 1) * (1 - s.e)));
    CHECK(b.contains(pl::footnote27_temperature(s)));
    // Its width is the two forms' difference and their leading-order ambiguity, nothing more.
    CHECK(b.hi - b.lo ==
          approx(std::abs(1 - (s.N - 1) * (1 - s.e) - pl::footnote27_temperature(s)) +
                     2 * pl::footnote27_ambiguity(s),
                 1e-12));
  }
  // In the elastic limit both forms give T0: the band shrinks to the wall's temperature.
  const pl::Band elastic = pl::footnote27_band(system_of(187, 1.0));
  CHECK(elastic.lo == approx(1.0));
  CHECK(elastic.hi == approx(1.0));
}

TEST_CASE("Eq. (17) at the boundary region's resolution allows both one-rod densities",
          "[analysis][claims]") {
  const pl::System s = system_of(187, 0.9999);
  const double x1 = s.x1_packed();
  SECTION("a boundary region around x1 holds the free length and the centre's range") {
    const pl::Band b = pl::eq17_band({x1 - 20, x1 + 20});
    CHECK(b.contains(pl::commuter_density(s)));         // 1/(L/d - (N - 1))
    CHECK(b.contains(pl::commuter_centre_density(s)));  // 1/(L/d - N)
    CHECK(b.lo == approx(1 / (x1 + 20)));
    CHECK(b.hi == approx(1 / (x1 - 20)));
    CHECK(b.source == pl::ToleranceSource::PhysicalScale);
  }
  SECTION("a dilute density with a second rod in the gas lies outside it") {
    CHECK_FALSE(pl::eq17_band({x1 - 20, x1 + 20}).contains(2 * pl::commuter_density(s)));
  }
  SECTION("the edge band is the same region, relative to x1") {
    const pl::Band e = pl::edge_band(s, {x1 - 5, x1 + 30});
    CHECK(e.lo == approx(-5));
    CHECK(e.hi == approx(30));
  }
}

TEST_CASE("Always one rod in the gas allows under 1 % of the time with more",
          "[analysis][claims]") {
  const pl::Band b = pl::one_rod_band();
  CHECK(b.contains(0.0));
  CHECK(b.contains(0.0099));
  CHECK_FALSE(b.contains(0.054));  // e = 0.999 at N = 187 in the release
}
