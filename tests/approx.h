#pragma once
// The one approximate comparison of the test suite. Tests state their tolerance explicitly;
// kRoundOff is the tolerance for quantities that are exact up to floating-point round-off.
#include <catch2/catch.hpp>
#include <cmath>

namespace knudsen::test {

constexpr double kRoundOff = 1e-12;

// |a - b| <= rel * max(|a|, |b|) + abs.
inline Approx approx(double expected, double rel = kRoundOff, double abs = 0.0) {
  return Approx(expected).epsilon(rel).margin(abs);
}

}  // namespace knudsen::test
