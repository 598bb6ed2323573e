// tools/or-failed.sh, the sweep's wrapper that records a point that cannot be made: an inelastic
// collapse becomes a data point, a usage error (the same exit status) stops make.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <string>

#include "../cli.h"

using namespace knudsen::test;

namespace {
// Runs the wrapper around `knudsen ARGS` writing OUT; its exit status.
int or_failed(const std::string& out, const std::string& args) {
  const std::string cmd = std::string(KNUDSEN_SOURCE_DIR) + "/tools/or-failed.sh " + out + " -- " +
                          KNUDSEN_BINARY + " " + args + " 2>/dev/null >/dev/null";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}
}  // namespace

TEST_CASE("Only the engine's inelastic collapse is recorded as a failed point",
          "[tools][sweep][or-failed]") {
  SECTION("a collapse (N epsilon = 19) is recorded and the wrapper succeeds") {
    const std::string out = scratch("collapse.json");
    const std::string x = scratch("collapse-md.json");
    CHECK(or_failed(out, "md --N 20 --e 0.2236 --duration 10 --quiet --out " + x) == 0);
    REQUIRE(file_exists(out));
    const auto j = read_json(out);
    CAPTURE(j.dump());
    CHECK(j.at("failed").get<std::string>().find("inelastic collapse at t =") != std::string::npos);
    CHECK_FALSE(file_exists(x));
  }
  SECTION("a mistyped parameter, also exit status 2, is passed on and leaves no record") {
    const std::string out = scratch("usage.json");
    CHECK(or_failed(out, "md --N 20 --e 0.99 --duration 1 --seeed 3 --out " +
                             scratch("usage-md.json")) == 2);
    CHECK_FALSE(file_exists(out));
  }
  SECTION("a missing scene file is passed on too") {
    const std::string out = scratch("missing.json");
    CHECK(or_failed(out, "md --scene " + scratch("no-such-scene.json") + " --out " +
                             scratch("missing-md.json")) == 2);
    CHECK_FALSE(file_exists(out));
  }
}
