// knudsen report-numbers: every number of paper/report.tex as LaTeX macros, from the data.
#include "report/report_numbers.h"

#include "analysis/claims.h"
#include "analysis/provenance.h"
#include "analysis/run_data.h"
#include "common/command.h"
#include "common/error.h"
#include "common/json_file.h"
#include "common/output.h"
#include "common/params.h"
#include "report/claims_json.h"
#include "report/claims_table.h"
#include "report/convergence_numbers.h"
#include "report/figure_numbers.h"
#include "report/provenance_numbers.h"
#include "report/relaxation_numbers.h"

namespace knudsen {
namespace {

int run_report_numbers(const Params& p, int, char**) {
  check_writable(p.text("out"), "--out");
  const nlohmann::json plan = read_json_file(p.text("plan"), "plan");
  const analysis::DataLocation where{p.text("data"), p.text("suffix")};
  auto r = report::collect_report_numbers(plan, where);
  report::figure_numbers(r.numbers, plan, where);
  report::convergence_numbers(r.numbers, plan, where);
  report::relaxation_numbers(r.numbers, plan, where);
  const auto claims = analysis::measure_claims(plan, where);
  report::claims_numbers(r.numbers, claims);
  const auto one_commuter = analysis::one_commuter_scenes(where, r.md_scenes);
  report::one_commuter_numbers(r.numbers, one_commuter);
  report::provenance_numbers(r.numbers, analysis::read_sources(p.text("sources"), where),
                             p.text("fidelity"));
  const double shard_hours = p.real("shard-hours");
  if (!(shard_hours > 0))
    throw UsageError("--shard-hours must be > 0 (the CPU hours of one paper shard, SHARD_HOURS)");
  r.numbers.number("build", "shardhours", shard_hours, 2);
  r.numbers.set("build", "suffix", p.text("suffix"));
  r.numbers.set("build", "version", version());
  write_file_atomically(p.text("out"), r.numbers.text());
  if (p.has("widths")) write_file_atomically(p.text("widths"), report::width_table(r.widths));
  if (p.has("claims"))
    write_file_atomically(
        p.text("claims"),
        report::claims_json(claims, report::one_commuter_json(one_commuter)).dump(1) + "\n");
  return 0;
}

using K = ParamKind;
const CommandRegistration reg{
    "report-numbers",
    "the report's numbers as LaTeX macros, from the data",
    {{"plan",
      K::Text,
      "paper/checks.json",
      "the check plan (names the data files)",
      {},
      false,
      false},
     {"data", K::Text, "data", "directory of the data files", {}, false, false},
     {"suffix", K::Text, "", "fidelity suffix of the data files", {}, false, false},
     {"fidelity",
      K::Choice,
      "default",
      "the fidelity of the runs made by this build",
      {"quick", "default", "paper"},
      false,
      false},
     {"sources",
      K::Text,
      nullptr,
      "directory of the MD runs' sources, <stem>.txt: release match|stale, or run FIDELITY",
      {},
      false,
      false},
     {"shard-hours",
      K::Real,
      nullptr,
      "the CPU hours a shard of the paper's build takes at most (the pipeline's SHARD_HOURS)",
      {},
      false,
      false},
     {"out", K::Text, nullptr, "the LaTeX macros", {}, false, false},
     {"widths", K::Text, nullptr, "the transition-width table", {}, true, false},
     {"claims", K::Text, nullptr, "the claims table as data (claims.json)", {}, true, false}},
    &run_report_numbers};

}  // namespace
}  // namespace knudsen
