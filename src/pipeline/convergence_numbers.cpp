#include "pipeline/convergence_numbers.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "common/error.h"
#include "common/json_file.h"
#include "pipeline/measures.h"
#include "pipeline/run_data.h"

namespace knudsen::pipeline {
namespace {

struct Quantity {
  const char *name, *latex, *key;
};
constexpr Quantity kQuantities[] = {{"dilute_n", "$\\tilde n$", "dilute"},
                                    {"plateau_T", "$\\tilde T$", "plateau"},
                                    {"spread_S", "$S$", "spread"}};

// The reasons of runs/summaries.h (joined by "; "), each in a few words.
std::string short_reason(const std::string& why) {
  static const std::pair<const char*, const char*> kShort[] = {
      {"one replica", "one replica"},
      {"plateau", "blocking plateau not reached"},
      {"scatter more", "replicas scatter beyond blocking"},
      {"expansions reached", "too few deep expansions"},
      {"blocking error is zero", "no blocking error"},
      {"drifts", "drifts: not stationary"},
      {"carries the scatter", "one replica carries the scatter"},
      {"the gas held more", "too few multi-commuter episodes"}};
  std::string out;
  for (const auto& [key, words] : kShort)
    if (why.find(key) != std::string::npos) out += (out.empty() ? "" : "; ") + std::string(words);
  return !out.empty() ? out : why.empty() ? "no summary" : why;
}

std::string verdict(const Estimate& e) {
  return e.converged ? "yes" : "no (" + short_reason(e.why) + ")";
}

std::vector<std::string> stems_at(const nlohmann::json& report, const char* key) {
  std::vector<std::string> v;
  if (!report.contains(key)) return v;
  if (!report.at(key).is_array())
    throw UsageError(std::string("check plan: report.") + key + " must be a list of md stems");
  for (const auto& s : report.at(key)) v.push_back(s.get<std::string>());
  return v;
}

}  // namespace

void convergence_numbers(LatexNumbers& out, const nlohmann::json& plan, const DataLocation& where) {
  const auto report = plan.value("report", nlohmann::json::object());
  std::map<std::string, MdResult> md;
  auto run = [&](const std::string& stem) -> const MdResult& {
    if (!md.count(stem)) md.emplace(stem, load_md(where.path(stem)));
    return md.at(stem);
  };

  // Figure by figure.
  const auto figures = report.value("figure_scenes", nlohmann::json::object());
  for (const auto& [figure, stems] : figures.items()) {
    std::string text = "\\emph{Convergence at fidelity \\kn{build}{fidelity}:} ";
    bool first = true;
    for (const auto& s : stems) {
      const std::string stem = s.get<std::string>();
      const MdResult& m = run(stem);
      text += std::string(first ? "" : "; ") + "\\texttt{" + latex_text(stem) + "}: ";
      first = false;
      // The quantities that share a verdict are named together: "n and T not converged (why)".
      std::vector<std::pair<std::string, std::vector<std::string>>> groups;
      for (const auto& Q : kQuantities) {
        const Estimate e = md_summary(m, Q.name);
        const std::string v =
            e.converged ? "converged" : "not converged (" + short_reason(e.why) + ")";
        auto g = std::find_if(groups.begin(), groups.end(),
                              [&](const auto& gr) { return gr.first == v; });
        if (g == groups.end()) g = groups.insert(groups.end(), {v, {}});
        g->second.push_back(Q.latex);
      }
      for (std::size_t i = 0; i < groups.size(); ++i)
        text += std::string(i ? ", " : "") + latex_join(groups[i].second) + " " + groups[i].first;
    }
    out.set(figure, "convergence", text + ".");
  }

  // The convergence table and its slopes.
  std::string table;
  for (const auto& stem : stems_at(report, "convergence")) {
    const MdResult& m = run(stem);
    const std::string f = where.path(stem + "-convergence");
    const nlohmann::json c = read_json_file(f, "convergence result");
    out.set("conv", "minbatches", std::to_string(std::lround(number_at(c, "/slopes/min_batches"))));
    for (std::size_t q = 0; q < std::size(kQuantities); ++q) {
      const auto& Q = kQuantities[q];
      const Estimate e = md_summary(m, Q.name);
      const double blk = number_at(c, std::string("/slopes/") + Q.name + "/error_blocking");
      const double rep = number_at(c, std::string("/slopes/") + Q.name + "/error_replicas");
      out.number("conv", latex_key(stem) + Q.key + "blk", blk, 2);
      out.number("conv", latex_key(stem) + Q.key + "rep", rep, 2);
      table += (q ? std::string() : "\\texttt{" + latex_text(stem) + "}") + " & " + Q.latex +
               " & $" + latex_pm(e.value, e.err) + "$ & " + verdict(e) + " & $" +
               latex_number(blk, 2) + "$ & $" + latex_number(rep, 2) + "$\\\\\n";
    }
  }
  out.set("conv", "table", table);

  // The shares the expansions carry.
  std::string shares;
  for (const auto& stem : stems_at(report, "expansions")) {
    const std::string f = where.path(stem + "-expansion-stats");
    const nlohmann::json x = read_json_file(f, "expansion statistics");
    auto num = [](double v, int d = 2) { return "$" + latex_number(v, d) + "$"; };
    shares += "\\texttt{" + latex_text(stem) + "} & " +
              std::to_string(std::lround(number_at(x, "/count"))) + " & " +
              num(number_at(x, "/mean_waiting_t0"));
    for (const char* k : {"/shares/0", "/shares/1"})
      for (const char* v : {"/time", "/density", "/spread"})
        shares += " & " + num(number_at(x, std::string(k) + v));
    shares += "\\\\\n";
  }
  out.set("rare", "shares", shares);

  // The multi-commuter states (meta.gas): the time at k >= 2, the independent episodes and
  // their rate with its Poisson 95% interval (3 / T for none), the longest closed one.
  std::string gas;
  for (const auto& stem : stems_at(report, "expansions")) {
    const MdResult& m = run(stem);
    const auto* g = m.meta.contains("gas") ? &m.meta.at("gas") : nullptr;
    if (!g) {
      gas += "\\texttt{" + latex_text(stem) + "} & \\multicolumn{5}{l}{no gas count}\\\\\n";
      continue;
    }
    const double T = number_at(*g, "/averaged_time_t0");
    const auto fraction = g->at("time_fraction");
    const double one =
        fraction.empty() || !fraction.at(0).is_number() ? NAN : fraction.at(0).get<double>();
    const long long episodes = std::lround(number_at(*g, "/episodes/count"));
    const double rate = episodes > 0 ? episodes / T * 1e6 : NAN;
    auto num = [](double v, int d = 2) { return "$" + latex_number(v, d) + "$"; };
    gas += "\\texttt{" + latex_text(stem) + "} & " + num(T) + " & " + num(1 - one) + " & " +
           std::to_string(episodes) + " & " +
           (episodes > 0 ? num(rate) : "$<" + latex_number(3 / T * 1e6, 2) + "$") + " & " +
           (episodes > 0 ? num(number_at(*g, "/episodes/longest_closed_t0")) : std::string("--")) +
           "\\\\\n";
  }
  out.set("rare", "gas", gas);
}

}  // namespace knudsen::pipeline
