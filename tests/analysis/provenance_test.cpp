// Each MD run's source as the report states it: taken from the release (with or without this
// build's still making its bits) or run by this build at a fidelity.
#include "analysis/provenance.h"

#include <catch2/catch.hpp>
#include <string>

#include "common/error.h"

using namespace knudsen::analysis;

TEST_CASE("A sources line is one of the three forms the pipeline writes",
          "[analysis][provenance]") {
  CHECK(parse_source("release match", "f").from_release);
  CHECK_FALSE(parse_source("release match", "f").stale);
  CHECK(parse_source("release stale", "f").stale);
  CHECK(parse_source("run default", "f").fidelity == "default");
  CHECK(parse_source("run quick", "f").fidelity == "quick");
  for (const char* bad : {"", "release", "release maybe", "run", "run best", "run default extra"})
    CHECK_THROWS_AS(parse_source(bad, "f"), knudsen::UsageError);
}
