#include "pipeline/relaxation_numbers.h"

#include <cctype>
#include <cmath>
#include <string>

#include "common/error.h"
#include "common/json_file.h"
#include "pipeline/run_data.h"
#include "runs/relaxation.h"
#include "runs/summaries.h"

namespace knudsen::pipeline {
namespace {

double number_at(const nlohmann::json& j, const std::string& pointer) {
  const auto p = nlohmann::json::json_pointer(pointer);
  return j.contains(p) && j.at(p).is_number() ? j.at(p).get<double>() : NAN;
}

std::string key_of(const std::string& s) {
  std::string out;
  for (char c : s)
    if (std::isalnum(static_cast<unsigned char>(c))) out += c;
  return out;
}

// One observable's tau as the table shows it: "tau [lo, hi]" when resolved, the first window's
// bound when it relaxed at once, the relaxation run's bound when it did not relax.
std::string tau_cell(const nlohmann::json& fit, double first_window, double run) {
  const std::string state = fit.value("state", std::string("?"));
  if (state == "relaxed at once") return "$<" + latex_number(first_window, 2) + "$";
  if (state == "not relaxed") return "$>" + latex_number(run, 2) + "$";
  return "$" + latex_number(number_at(fit, "/tau_t0"), 2) + "$\\,[" +
         latex_number(number_at(fit, "/tau_lo_t0"), 2) + ", " +
         latex_number(number_at(fit, "/tau_hi_t0"), 2) + "]";
}

}  // namespace

void relaxation_numbers(LatexNumbers& out, const nlohmann::json& plan, const DataLocation& where) {
  const auto report = plan.value("report", nlohmann::json::object());
  if (!report.contains("relaxation") || !report.at("relaxation").is_array())
    throw UsageError("check plan: report.relaxation must be a list of md stems");
  std::string table;
  for (const auto& s : report.at("relaxation")) {
    const std::string stem = s.get<std::string>();
    const MdResult m = load_md(where.path(stem));
    for (const std::string start : {"cluster", "homogeneous"}) {
      const nlohmann::json r =
          read_json_file(where.path(stem + "-relaxation-" + start), "relaxation result");
      table += (start == "cluster" ? "\\texttt{" + latex_text(stem) + "}" : std::string()) + " & " +
               start;
      const double first = number_at(r, "/observables/spread_S/windows/t_hi/0");
      const auto& t_hi = r.at(nlohmann::json::json_pointer("/observables/spread_S/windows/t_hi"));
      const double run = t_hi.empty() ? NAN : t_hi.back().get<double>();
      for (const auto& name : runs::summary_names())
        table += " & " + tau_cell(r.at("observables").at(name).at("fit"), first, run);
      const double needed = number_at(r, "/transient_needed_t0");
      table += " & " + (std::isfinite(needed) ? "$" + latex_number(needed, 2) + "$"
                                              : std::string("not resolved"));
      table += start == "cluster"
                   ? " & $" + latex_number(m.meta.at("params").value("transient", NAN), 2) + "$"
                   : std::string(" & ");
      table += "\\\\\n";
      const std::string k = key_of(stem) + start;
      const std::string slowest = r.value("slowest", std::string());
      out.number(
          "relax", k + "tau",
          slowest.empty() ? NAN : number_at(r.at("observables").at(slowest), "/fit/tau_hi_t0"), 2);
      out.number("relax", k + "needed", needed, 2);
    }
  }
  out.set("relax", "table", table);
  out.number("relax", "taus", runs::kTransientTaus, 1);
}

}  // namespace knudsen::pipeline
