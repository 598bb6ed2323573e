// The standard error of a mean over independent replicas.
#include "runs/standard_error.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "approx.h"

using knudsen::test::approx;

TEST_CASE("The standard error over replicas is their scatter over sqrt(R)", "[runs]") {
  SECTION("two values a apart have the error a/2") {
    CHECK(knudsen::runs::standard_error({1.0, 3.0}) == approx(1.0));
  }
  SECTION("four values: sample variance 5/3 over 4") {
    CHECK(knudsen::runs::standard_error({1.0, 2.0, 3.0, 4.0}) == approx(std::sqrt(5.0 / 12.0)));
  }
  SECTION("fewer than two values have no error") {
    CHECK(std::isnan(knudsen::runs::standard_error({})));
    CHECK(std::isnan(knudsen::runs::standard_error({2.0})));
  }
}
