#include "report/relaxation_numbers.h"

#include <cctype>
#include <cmath>
#include <string>

#include "analysis/measures.h"
#include "analysis/run_data.h"
#include "common/error.h"
#include "common/json_file.h"
#include "report/summary_names.h"
#include "runs/relaxation.h"
#include "runs/summaries.h"

namespace knudsen::report {

using namespace analysis;
namespace {

// One observable's tau as the table shows it: "tau [lo, hi]", beta, when resolved, the first
// window's bound when it relaxed at once, the relaxation run's bound when it did not relax.
std::string tau_cell(const nlohmann::json& fit, double first_window, double run) {
  const std::string state = fit.value("state", std::string("?"));
  if (state == "relaxed at once") return "$<" + latex_number(first_window, 2) + "$";
  if (state == "not relaxed") return "$>" + latex_number(run, 2) + "$";
  return "$" + latex_number(number_at(fit, "/tau_t0"), 2) + "\\,[" +
         latex_number(number_at(fit, "/tau_lo_t0"), 2) + ", " +
         latex_number(number_at(fit, "/tau_hi_t0"), 2) +
         "]$, $\\beta=" + latex_number(number_at(fit, "/beta"), 2) + "$";
}

}  // namespace

void relaxation_numbers(LatexNumbers& out, const nlohmann::json& plan, const DataLocation& where) {
  const auto report = plan.value("report", nlohmann::json::object());
  const auto* starts = report.contains("relaxation") ? &report.at("relaxation") : nullptr;
  if (!starts || !starts->is_object())
    throw UsageError("check plan: report.relaxation must map each start to a list of md stems");
  std::string table;
  for (const auto& [start, stems] : starts->items()) {
    for (const auto& s : stems) {
      const std::string stem = s.get<std::string>();
      const MdResult m = load_md(where.path(stem));
      const nlohmann::json r =
          read_json_file(where.path(stem + "-relaxation-" + start), "relaxation result");
      const auto& t_hi = r.at(nlohmann::json::json_pointer("/observables/spread_S/windows/t_hi"));
      const double first = t_hi.empty() ? NAN : t_hi.front().get<double>();
      const double run = t_hi.empty() ? NAN : t_hi.back().get<double>();
      table += "\\texttt{" + latex_text(stem) + "} & " + start;
      for (const auto& name : runs::summary_names())
        table += " & " + tau_cell(r.at("observables").at(name).at("fit"), first, run);
      const double needed = number_at(r, "/transient_needed_t0");
      table += " & " + (std::isfinite(needed) ? "$" + latex_number(needed, 2) + "$"
                                              : std::string("not resolved"));
      table += " & $" + latex_number(m.meta.at("params").value("transient", NAN), 2) + "$\\\\\n";
      const std::string k = latex_key(stem) + start;
      const std::string slowest = r.value("slowest", std::string());
      const auto& fit =
          slowest.empty() ? nlohmann::json() : r.at("observables").at(slowest).at("fit");
      out.number("relax", k + "tau", fit.is_object() ? number_at(fit, "/tau_t0") : NAN, 2);
      out.number("relax", k + "beta", fit.is_object() ? number_at(fit, "/beta") : NAN, 2);
      out.number("relax", k + "needed", needed, 2);
      out.set("relax", k + "slowest", summary_latex_name(slowest));
    }
  }
  out.set("relax", "table", table);
  out.number("relax", "taus", runs::kTransientTaus, 1);
}

}  // namespace knudsen::report
