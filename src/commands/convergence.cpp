// knudsen convergence: the summaries of an md result's nested prefixes (runs/convergence.h), for
// the convergence figure: the estimate and both errors of the window's density and temperature
// and of S against the averaging time, and the slope of each error on log-log axes.
#include "runs/convergence.h"

#include "common/command.h"
#include "common/error.h"
#include "common/output.h"
#include "common/params.h"
#include "runs/result_json.h"

namespace knudsen {
namespace {

int run_convergence(const Params& p, int argc, char** argv) {
  const std::string in = p.text("in");
  const runs::MdResult m = runs::read_md_result(in, runs::MdContent::Records);
  check_writable(p.text("out"), "--out");
  const double t0 = m.sys.t0(), bin = m.meta.at("params").at("bin").get<double>();
  const auto prefixes = runs::prefix_summaries(m.records, m.sys, bin);
  const auto& names = runs::convergence_names();
  const auto& last = prefixes.back();

  nlohmann::json j;
  j["meta"] = provenance("convergence", p, argc, argv);
  j["meta"]["source"] = in;
  j["meta"]["replicas"] = m.records.size();
  j["meta"]["definition"] =
      "the first b batches of every replica, b = B, B/sqrt(2), B/2, ... (B the batches of "
      "each); each prefix's summaries as meta.observables makes the whole run's; t_t0 the "
      "prefix's averaging time summed over replicas; X_over_final divided by the longest "
      "prefix's value";
  j["rows"] = nlohmann::json::array();
  for (const auto& pr : prefixes) {
    nlohmann::json row = {{"batches", pr.batches}, {"t_t0", pr.averaged_time / t0}};
    for (std::size_t q = 0; q < names.size(); ++q) {
      const auto& s = pr.observables[q];
      const double f = last.observables[q].value;
      auto o = runs::summary_json(s, t0);
      o["value_over_final"] = number_or_null(s.value / f);
      o["error_over_final"] = number_or_null(s.error / f);
      o["error_blocking_over_final"] = number_or_null(s.error_blocking / f);
      o["error_replicas_over_final"] = number_or_null(s.error_replicas / f);
      row[names[q]] = o;
    }
    j["rows"].push_back(row);
  }
  j["slopes"] = {{"min_batches", runs::kSlopeMinBatches}};
  for (std::size_t q = 0; q < names.size(); ++q)
    j["slopes"][names[q]] = {
        {"error_blocking", number_or_null(runs::error_slope(prefixes, q, false))},
        {"error_replicas", number_or_null(runs::error_slope(prefixes, q, true))}};
  write_file_atomically(p.text("out"), dump_json(j));
  return 0;
}

using K = ParamKind;
const CommandRegistration reg{
    "convergence",
    "the summaries of an md result's nested prefixes, against averaging time",
    {{"in", K::Text, nullptr, "a knudsen md result (or merge)", {}, false, false},
     {"out", K::Text, nullptr, "the prefixes' summaries (JSON)", {}, false, false}},
    &run_convergence};

}  // namespace
}  // namespace knudsen
