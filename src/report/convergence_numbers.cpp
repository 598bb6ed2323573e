#include "report/convergence_numbers.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

#include "analysis/measures.h"
#include "analysis/run_data.h"
#include "common/error.h"
#include "common/json_file.h"
#include "observers/gas_count.h"
#include "runs/summaries.h"

namespace knudsen::report {

using namespace analysis;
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

std::vector<std::string> report_stems_at(const nlohmann::json& report, const char* key) {
  std::vector<std::string> v;
  if (!report.contains(key)) return v;
  if (!report.at(key).is_array())
    throw UsageError(std::string("check plan: report.") + key + " must be a list of md stems");
  for (const auto& s : report.at(key)) v.push_back(s.get<std::string>());
  return v;
}

// One scene's lifetimes in words: the cv, the mean residual life of the episodes that lasted
// kMerge (when any did) and the mean lifetime.
std::string lifetime_phrase(long long count, double mean, double resid, double cv) {
  const std::string merge = "$" + latex_exact(observers::GasCount::kMerge) + "\\,t_0$";
  const std::string mean_text = "$" + latex_number(mean, 2) + "\\,t_0$";
  if (count == 0) return "no episode was seen";
  if (count == 1) return "the one episode seen lasted " + mean_text;
  const std::string cv_text = "the cv is $" + latex_number(cv, 2) + "$";
  if (!std::isfinite(resid))
    return cv_text + " and the mean lifetime " + mean_text + ", none of the " +
           std::to_string(count) + " episodes lasting " + merge;
  return cv_text + " and an episode that has lasted " + merge + " has on average $" +
         latex_number(resid, 2) + "\\,t_0$ still to go, against a mean lifetime of " + mean_text;
}

// The multi-commuter episodes of every scene of "report"."expansions" (knudsen expansions,
// "gas"; runs/gas_statistics.h): lifetimes, the time at k >= 2 and what the episodes add to the
// window's density, and the per-scene verdict on the paper's one-rod density.
template <class Run>
void gas_episode_numbers(LatexNumbers& out, const nlohmann::json& report, const DataLocation& where,
                         Run& run) {
  constexpr int kSettle = runs::kDeep;  // the rule of ten (runs/summaries.h)
  auto num = [](double v, int d = 2) {
    return std::isfinite(v) ? "$" + latex_number(v, d) + "$" : std::string("--");
  };
  auto value = [](const nlohmann::json& j, const char* ptr) {
    const auto& v = j.at(nlohmann::json::json_pointer(ptr));
    return v.is_number() ? v.get<double>() : NAN;
  };
  std::string lifetimes, density;
  std::map<std::string, double> mean_of, residual_of, neps_of;
  for (const auto& stem : report_stems_at(report, "expansions")) {
    const MdResult& m = run(stem);
    const nlohmann::json x =
        read_json_file(where.path(stem + "-expansion-stats"), "expansion statistics");
    const std::string row = "\\texttt{" + latex_text(stem) + "}";
    if (!x.contains("gas") || !m.meta.contains("gas")) {
      lifetimes += row + " & \\multicolumn{6}{l}{no gas count}\\\\\n";
      density += row + " & \\multicolumn{6}{l}{no gas count}\\\\\n";
      continue;
    }
    const nlohmann::json& g = x.at("gas");
    const std::string key = latex_key(stem);
    const double T = value(g, "/averaged_time_t0");
    const long long count = std::lround(value(g, "/count"));
    // The episodes weighted by their durations, as the run's summaries count them.
    const double neff = number_at(m.meta, "/gas/episodes/effective");
    const double mean = value(g, "/mean_duration_t0"), resid = value(g, "/residual_at_merge_t0");
    const double cv = value(g, "/cv_duration"), gap = value(g, "/mean_gap_t0");
    const double f = value(g, "/high_fraction/value"), ferr = value(g, "/high_fraction/error");
    double km1 = 0;  // the time average of k - 1 (the overflow bin counted at kMaxK + 1)
    const auto& fr = g.at("/time_fraction/fraction"_json_pointer);
    for (std::size_t k = 0; k < fr.size(); ++k)
      if (fr[k].is_number()) km1 += static_cast<double>(k) * fr[k].get<double>();
    const double free_sites = m.sys.L / m.sys.d - m.sys.N;
    const Estimate n = md_summary(m, "dilute_n");
    const double excess = n.value * free_sites - 1, excess_err = n.err * free_sites;
    const double neps = m.sys.N * (1 - m.sys.e * m.sys.e);
    const double coverage = number_at(m.meta, "/gas/episodes/coverage");
    mean_of[stem] = mean;
    residual_of[stem] = resid;
    neps_of[stem] = neps;

    out.number("gas", key + "rate", count / T * 1e6, 2);
    out.number("gas", key + "neps", neps, 2);
    out.set("gas", key + "excess", latex_pm(100 * excess, 100 * excess_err));
    out.set("gas", key + "life", lifetime_phrase(count, mean, resid, cv));

    lifetimes += row + " & " + std::to_string(count) + " & " + num(count / T * 1e6) + " & " +
                 num(mean) + " & " + num(resid) + " & " + num(cv) + " & " + num(gap) + "\\\\\n";
    // The comparison with one rod over L/d - N for the time average ("open" where the data cannot
    // make it; the verdict words of the claims table are that table's alone).
    std::string verdict;
    const bool normal = coverage >= runs::kRareCoverage;
    if (count == 0)
      verdict = "none seen";
    else if (!normal && neff < kSettle)
      verdict = "open: the episodes are worth " + latex_number(neff, 2) +
                " by their durations; $\\sim" + latex_number(T * kSettle / std::max(neff, 1.0), 1) +
                "\\,t_0$ would settle it";
    else if (!n.converged)
      verdict = "open: $\\tilde n$ not converged";
    else if (std::abs(excess) <= 3 * excess_err)
      verdict = "holds within $3\\sigma$";
    else
      verdict =
          std::string(excess > 0 ? "exceeded" : "undershot") + (normal ? " (normal state)" : "");
    out.set("gas", key + "verdict", verdict);
    const auto e = x.at("gas").at("effect");
    auto ratio = [&](const char* k) {
      return e.contains(k) && e.at(k).is_number() ? num(e.at(k).get<double>(), 3)
                                                  : std::string("--");
    };
    density += row + " & $" + (std::isfinite(ferr) ? latex_pm(f, ferr) : latex_number(f, 2)) +
               "$ & " + num(km1) + " & $" + latex_pm(100 * excess, 100 * excess_err) + "$ & " +
               ratio("temperature") + " & " + ratio("spread") + " & " + num(neff) + " & " +
               verdict + "\\\\\n";
  }
  out.set("gas", "lifetimes", lifetimes);
  out.set("gas", "density", density);
  out.exact("gas", "merge", observers::GasCount::kMerge);
  out.set("gas", "settlecount", std::to_string(kSettle));

  // The scaling test: the lifetimes of two scenes of "report"."gas_scaling" against what a loss
  // per pass in proportion to N epsilon would give, (N eps)_b / (N eps)_a.
  const auto pair = report_stems_at(report, "gas_scaling");
  if (pair.size() == 2 && mean_of.count(pair[0]) && mean_of.count(pair[1])) {
    const auto &a = pair[0], &b = pair[1];
    out.number("gas", "scalemean", mean_of[a] / mean_of[b], 2);
    const double resid_ratio = residual_of[a] / residual_of[b];
    out.set("gas", "scaleresid",
            std::isfinite(resid_ratio)
                ? ", their residual lives past $" + latex_exact(observers::GasCount::kMerge) +
                      "\\,t_0$ in the ratio $" + latex_number(resid_ratio, 2) + "$,"
                : std::string(" (too few lasted $") + latex_exact(observers::GasCount::kMerge) +
                      "\\,t_0$ for a ratio of residual lives),");
    out.number("gas", "scaleneps", neps_of[b] / neps_of[a], 2);
  } else if (!pair.empty()) {
    throw UsageError("check plan: report.gas_scaling must name two scenes of report.expansions");
  }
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
  for (const auto& stem : report_stems_at(report, "convergence")) {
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
  for (const auto& stem : report_stems_at(report, "expansions")) {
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
  for (const auto& stem : report_stems_at(report, "expansions")) {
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
  gas_episode_numbers(out, report, where, run);
}

}  // namespace knudsen::report
