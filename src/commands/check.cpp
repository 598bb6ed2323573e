// knudsen check: the figure-data checks of `make check` (plan in paper/checks.json).
#include <cstdio>

#include "analysis/checks.h"
#include "analysis/run_data.h"
#include "common/command.h"
#include "common/json_file.h"
#include "common/params.h"

namespace knudsen {
namespace {

int run_check_command(const Params& p, int, char**) {
  nlohmann::json plan = read_json_file(p.text("plan"), "plan");
  if (p.has("figure") && plan.contains("checks")) {
    nlohmann::json kept = nlohmann::json::array();
    for (const auto& c : plan["checks"])
      if (c.value("figure", "") == p.text("figure")) kept.push_back(c);
    plan["checks"] = kept;
  }
  const bool partial = p.text("missing") == "unpublished";
  const auto results = analysis::run_plan(plan, {p.text("data"), p.text("suffix"), partial});
  int passed = 0, failed = 0, unsettled = 0, unpublished = 0;
  for (const auto& r : results) {
    std::printf("%s\n", analysis::describe(r).c_str());
    (!r.published ? unpublished : !r.converged ? unsettled : r.passed ? passed : failed)++;
  }
  // A quantity whose error is not established is neither: it has its own count.
  std::printf("check: %d passed, %d failed, %d not converged", passed, failed, unsettled);
  if (partial) std::printf(", %d not published", unpublished);
  std::printf("\n");
  return failed == 0 ? 0 : 1;
}

using K = ParamKind;
const CommandRegistration reg{
    "check",
    "figure-data checks against the physics (make check)",
    {{"plan", K::Text, "paper/checks.json", "the list of checks", {}, false, false},
     {"data", K::Text, "data", "directory of the data files", {}, false, false},
     {"suffix", K::Text, "", "fidelity suffix of the data files (e.g. -quick)", {}, false, false},
     {"figure", K::Text, nullptr, "run only this figure's checks", {}, true, false},
     {"missing",
      K::Choice,
      "fail",
      "a missing data file: fail its checks, or leave them unpublished (a partial release)",
      {"fail", "unpublished"},
      false,
      false}},
    &run_check_command};

}  // namespace
}  // namespace knudsen
