#include "engine/contact_time.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include "approx.h"

using knudsen::engine::contact_time;

namespace {
std::uint64_t bits_of(double x) {
  return std::bit_cast<std::uint64_t>(x);
}
}  // namespace

TEST_CASE("A gap's contact time is t + g / -rate to the bit when it closes, and never else",
          "[engine]") {
  constexpr double kNever = std::numeric_limits<double>::infinity();
  SECTION("a closing gap gets the time of the plain formula, bit for bit") {
    std::mt19937_64 gen(31);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int n = 0; n < 10000; ++n) {
      const double g = u(gen) * std::pow(10.0, -12 * u(gen)), t = 2048 * u(gen);
      const double rate = -std::pow(10.0, 6 - 12 * u(gen));
      CAPTURE(g, t, rate);
      REQUIRE(bits_of(contact_time(g, t, rate)) == bits_of(t + g / -rate));
    }
  }
  SECTION("a gap that closes at once, of value zero, closes now") {
    REQUIRE(contact_time(0.0, 3.5, -2.0) == 3.5);
  }
  SECTION("an opening or steady gap never closes, signed zeros and a zero gap included") {
    for (const double rate : {0.0, -0.0, 1e-300, 1.0, kNever}) {
      for (const double g : {0.0, 1e-9, 1.0}) {
        CAPTURE(rate, g);
        REQUIRE(contact_time(g, 7.0, rate) == kNever);
      }
    }
  }
}
