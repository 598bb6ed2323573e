// Each MD run's source in the report's words: the caption phrase of every run and the title
// page's account.
#include "report/provenance_numbers.h"

#include <catch2/catch.hpp>
#include <string>

using namespace knudsen::analysis;
using namespace knudsen::report;

namespace {
Source from_release(bool stale) {
  Source s;
  s.from_release = true;
  s.stale = stale;
  s.release_version = "0.1.0+gabc";
  return s;
}
Source run_at(const std::string& fidelity) {
  Source s;
  s.fidelity = fidelity;
  return s;
}
// The value of {stem}{key} in the numbers file.
std::string value(const LatexNumbers& n, const std::string& stem, const std::string& key) {
  const std::string text = n.text(), head = "kn@" + stem + "@" + key + "\\endcsname{";
  const auto at = text.find(head);
  if (at == std::string::npos) return "<none>";
  const auto from = at + head.size();
  return text.substr(from, text.find("}\n", from) - from);
}
}  // namespace

TEST_CASE("A report whose runs all come from the release says so, and a mixed one names both",
          "[report][provenance]") {
  SECTION("every run taken from the release: paper fidelity, the release's binary named") {
    LatexNumbers n;
    provenance_numbers(n, {{"fig1", from_release(false)}, {"fig3a", from_release(false)}},
                       "default");
    CHECK(value(n, "build", "fidelity") == "paper (the release)");
    CHECK(value(n, "fig1", "source").find("0.1.0+gabc") != std::string::npos);
    CHECK(value(n, "build", "sources").find("Run by this build") == std::string::npos);
  }
  SECTION("one scene edited and run now: mixed, and its caption says it was run by this build") {
    LatexNumbers n;
    provenance_numbers(n, {{"fig1", run_at("default")}, {"fig3a", from_release(false)}}, "default");
    CHECK(value(n, "build", "fidelity").rfind("mixed", 0) == 0);
    CHECK(value(n, "fig1", "source") == "run by this build at default fidelity");
    CHECK(value(n, "build", "sources").find("Run by this build at default fidelity") !=
          std::string::npos);
  }
  SECTION("no run from the release: the fidelity of the runs") {
    LatexNumbers n;
    provenance_numbers(n, {{"fig1", run_at("quick")}}, "quick");
    CHECK(value(n, "build", "fidelity") == "quick");
  }
  SECTION("stale bits: the title page and the caption say the results are not this build's") {
    LatexNumbers n;
    provenance_numbers(n, {{"fig1", from_release(true)}}, "default");
    CHECK(value(n, "fig1", "source").find("no longer makes") != std::string::npos);
    CHECK(value(n, "build", "sources").find("not of this build") != std::string::npos);
  }
}
