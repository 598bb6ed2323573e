#include "report/limits_numbers.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <vector>

#include "analysis/limits_map.h"
#include "common/json_file.h"
#include "common/number_text.h"
#include "observers/cluster_state.h"

namespace knudsen::report {

using namespace analysis;
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The verdict's state (analysis/limits_map.h, point_verdict) as a colour of the map's figure.
double code_of_state(const nlohmann::json& s) {
  if (s == "one commuter") return 1;
  if (s == "gas beside a cluster") return 2;
  if (s == "dense fluid" || s == "dilute fluid") return 3;
  if (s == "coexisting") return 4;
  if (s == "collapse") return 5;
  if (s == "undetermined") return 6;
  return 0;
}
// A value of a gnuplot table: its number_text, or NaN, which gnuplot skips, where there is none.
std::string gnuplot_value(double v) {
  return std::isfinite(v) ? number_text(v) : "NaN";
}
}  // namespace

std::string map_table(const nlohmann::json& map) {
  std::ostringstream o;
  o << "# N N_epsilon state(1 one commuter, 2 gas beside a cluster, 3 fluid, 4 coexisting, 5 "
       "collapse, 6 undetermined, 0 failed) one_steady_state"
       " k1 k1_err excess excess_err miss_n_hydro miss_T_hydro miss_n_hybrid miss_T_hybrid C"
       " C_err k2 k3plus k1_other tau_c tau_c_exceeds tau_m tau_m_exceeds miss_n_hybrid_fn27"
       " miss_T_hybrid_fn27 miss_n_hydro_C miss_T_hydro_C\n";
  for (const auto& p : map["points"]) {
    const std::string st =
        p.contains("models_against") ? p["models_against"].get<std::string>() : std::string();
    const nlohmann::json run = st.empty() ? nlohmann::json::object() : p["starts"][st];
    const nlohmann::json models = p.value("models", nlohmann::json::object());
    // The one-commuter share of the other start (the second the sweep names), where it ran.
    double other = kNaN;
    if (p.contains("starts"))
      for (const auto& [k, v] : p["starts"].items())
        if (k != st && v.contains("one_commuter_share"))
          other = v["one_commuter_share"].get<double>();
    o << p["N"].get<long long>() << " " << gnuplot_value(p["N_epsilon"].get<double>()) << " "
      << code_of_state(p["state"]) << " " << (p.value("agree", false) ? 1 : 0) << " "
      << gnuplot_value(number_at(run, "/one_commuter_share")) << " "
      << gnuplot_value(number_at(run, "/gas/k1/error")) << " "
      << gnuplot_value(number_at(run, "/dilute_excess/value")) << " "
      << gnuplot_value(number_at(run, "/dilute_excess/error")) << " "
      << gnuplot_value(number_at(models, "/hydro_fit/density")) << " "
      << gnuplot_value(number_at(models, "/hydro_fit/temperature")) << " "
      << gnuplot_value(number_at(models, "/hybrid/density")) << " "
      << gnuplot_value(number_at(models, "/hybrid/temperature")) << " "
      << gnuplot_value(number_at(models, "/hydro_fit/C/value")) << " "
      << gnuplot_value(number_at(models, "/hydro_fit/C/error")) << " "
      << gnuplot_value(number_at(run, "/gas/k2/value")) << " "
      << gnuplot_value(number_at(run, "/gas/k3plus/value")) << " " << gnuplot_value(other) << " "
      << gnuplot_value(number_at(p, "/starts/homogeneous/passage/median_t0")) << " "
      << gnuplot_value(number_at(p, "/starts/homogeneous/passage/median_exceeds_t0")) << " "
      << gnuplot_value(number_at(p, "/starts/cluster/passage/median_t0")) << " "
      << gnuplot_value(number_at(p, "/starts/cluster/passage/median_exceeds_t0")) << " "
      << gnuplot_value(number_at(models, "/hybrid_footnote27/density")) << " "
      << gnuplot_value(number_at(models, "/hybrid_footnote27/temperature")) << " "
      << gnuplot_value(number_at(models, "/hydro_release_C/density")) << " "
      << gnuplot_value(number_at(models, "/hydro_release_C/temperature")) << "\n";
  }
  return o.str();
}

std::string boundary_table(const nlohmann::json& map) {
  std::ostringstream o;
  o << "# N N_epsilon_half lo hi start(1 cluster, 2 homogeneous): the one-commuter share through "
       "1/2, one row per crossing\n";
  for (const auto& b : map["boundaries"])
    for (const auto& c : b["half_one_commuter"])
      o << b["N"].get<long long>() << " " << gnuplot_value(c["N_epsilon"].get<double>()) << " "
        << gnuplot_value(c["lo"].get<double>()) << " " << gnuplot_value(c["hi"].get<double>())
        << " " << (c["start"] == "cluster" ? 1 : 2) << "\n";
  return o.str();
}

void map_numbers(const nlohmann::json& map, const std::string& stem, LatexNumbers& out) {
  const MapTally t = map_tally(map);
  out.exact(stem, "onestart", t.one_start);
  out.exact(stem, "slack", observers::ClusterState::kSlack);
  out.exact(stem, "fluidexcess", 2 * observers::ClusterState::kSlack);
  out.number(stem, "maxdurationlo", t.max_duration.first, 1);
  out.number(stem, "maxdurationhi", t.max_duration.second, 1);
  for (const auto& [N, r] : t.averaging_by_N) {
    out.number(stem, "N" + std::to_string(N) + "averaginglo", r.first, 1);
    out.number(stem, "N" + std::to_string(N) + "averaginghi", r.second, 1);
  }
  out.exact(stem, "points", t.points);
  out.set(stem, "pointswords", number_word(t.points));
  out.exact(stem, "onecommuter", t.one_commuter);
  out.exact(stem, "several", t.several);
  out.exact(stem, "fluidized", t.fluidized);
  out.exact(stem, "undecided", t.undecided);
  out.exact(stem, "coexisting", t.coexisting);
  out.exact(stem, "undetermined", t.undetermined);
  out.exact(stem, "coexist", kCoexist);
  out.exact(stem, "failed", t.failed);
  out.exact(stem, "collapse", t.collapse);
  out.exact(stem, "fromrelease", t.from_release);
  out.exact(stem, "agree", t.agree);
  out.exact(stem, "bytarget", t.by_target);
  out.exact(stem, "bycap", t.by_cap);
  out.number(stem, "cpuhours", t.cpu_seconds / 3600, 2);
  out.exact(stem, "leftout", t.left_out);
  // Per N, over its undetermined points: how long the homogeneous start ran (t0 a replica) and
  // what one t0 of it cost (collisions a replica), the measure of its budget.
  std::map<long long, std::pair<double, double>> undet_time, undet_rate;
  auto widen = [](std::map<long long, std::pair<double, double>>& m, long long N, double v) {
    auto& r = m.try_emplace(N, v, v).first->second;
    r = {std::min(r.first, v), std::max(r.second, v)};
  };
  for (const auto& p : map["points"]) {
    if (p["state"] != "undetermined" || !p["starts"].contains("homogeneous")) continue;
    const auto& h = p["starts"]["homogeneous"];
    const double time = number_at(h, "/averaged_time_per_replica_t0");
    const double cost = number_at(h, "/collisions") / number_at(h, "/passage/replicas");
    if (!(time > 0) || !std::isfinite(cost)) continue;
    const long long N = p["N"].get<long long>();
    widen(undet_time, N, time);
    widen(undet_rate, N, cost / time);
  }
  for (const auto& [N, r] : undet_time) {
    out.number(stem, "N" + std::to_string(N) + "undethomtlo", r.first, 2);
    out.number(stem, "N" + std::to_string(N) + "undethomthi", r.second, 2);
  }
  for (const auto& [N, r] : undet_rate) {
    out.number(stem, "N" + std::to_string(N) + "undethomratelo", r.first, 2);
    out.number(stem, "N" + std::to_string(N) + "undethomratehi", r.second, 2);
  }
  // Per N: the crossings of one half and the fluidization bracket, as sentences' fragments.
  std::vector<std::string> halves, fluids, disagree;
  for (const auto& b : map["boundaries"]) {
    const std::string N = "$N = " + std::to_string(b["N"].get<long long>()) + "$";
    for (const auto& c : b["half_one_commuter"])
      halves.push_back(N + " from the " + (c["start"] == "cluster" ? "packed" : "homogeneous") +
                       " start, $N\\varepsilon \\approx " +
                       latex_number(c["N_epsilon"].get<double>(), 2) + "$ (" +
                       (c["falling"].get<bool>() ? "falling" : "rising") + " between " +
                       latex_exact(c["lo"].get<double>(), 3) + " and " +
                       latex_exact(c["hi"].get<double>(), 3) + ")");
    if (!b["epsilon_crit"].is_null()) {
      const auto& f = b["epsilon_crit"];
      std::string t = N + ": ";
      const bool lo = f.contains("N_epsilon_not_clustered"), hi = f.contains("N_epsilon_clustered");
      if (lo && hi)
        t += "$" + latex_number(f["epsilon_not_clustered"].get<double>(), 2) +
             " < \\varepsilon_{\\mathrm{crit}} \\le " +
             latex_number(f["epsilon_clustered"].get<double>(), 2) + "$ ($N\\varepsilon$ from $" +
             latex_exact(f["N_epsilon_not_clustered"].get<double>(), 3) + "$ to $" +
             latex_exact(f["N_epsilon_clustered"].get<double>(), 3) + "$)";
      else if (hi)
        t += "the homogeneous start clusters down to $N\\varepsilon = " +
             latex_exact(f["N_epsilon_clustered"].get<double>(), 3) + "$, no decided point below";
      else if (lo)
        t += "no decided point clusters; the homogeneous start does not up to $N\\varepsilon = " +
             latex_exact(f["N_epsilon_not_clustered"].get<double>(), 3) + "$";
      const double xc = number_at(f, "/fit/x_c");
      if (std::isfinite(xc))
        t += ", fitted $N\\varepsilon_{\\mathrm{crit}} = " + latex_number(xc, 2) + "$ (" +
             latex_exact(number_at(f, "/fit/points"), 1) + " points)";
      if (lo || hi) fluids.push_back(t);
    }
    std::vector<std::string> at;
    for (const auto& v : b["coexisting"]) at.push_back("$" + latex_exact(v.get<double>(), 3) + "$");
    if (!at.empty()) disagree.push_back(N + " at $N\\varepsilon =$ " + latex_join(at));
  }
  // Per point (key: the point's name in letters and digits, e.g. N187Ne01 for N187-Ne0.1): its
  // state and status, and from the start the models use: the one-commuter share and the
  // percentage of time with more rods in the gas, the dilute excess, T in the one-commuter
  // state, the models' misses and the fitted C.
  for (const auto& p : map["points"]) {
    const std::string k = latex_key(p["name"].get<std::string>());
    out.set(stem, k + "state", latex_text(p["state"].get<std::string>()));
    out.set(stem, k + "status", latex_text(p.value("status", "")));
    // The first-passage times: tau_c from the homogeneous start, the packed start's tau_m, each
    // a median with its interval or a lower bound.
    for (const auto& [start, name] : {std::pair{"homogeneous", "tauc"}, {"cluster", "taum"}}) {
      const auto at = "/starts/" + std::string(start) + "/passage";
      const double med = number_at(p, at + "/median_t0");
      const double lb = number_at(p, at + "/median_exceeds_t0");
      if (std::isfinite(med))
        out.set(stem, k + name, "$" + latex_number(med, 2) + "\\,t_0$");
      else if (std::isfinite(lb))
        out.set(stem, k + name, "$>" + latex_number(lb, 2) + "\\,t_0$");
    }
    if (!p.contains("models_against")) continue;
    const auto& run = p["starts"][p["models_against"].get<std::string>()];
    const double f1 = number_at(run, "/gas/k1/value"), e1 = number_at(run, "/gas/k1/error");
    out.pm(stem, k + "share", number_at(run, "/one_commuter_share"), e1);
    out.pm(stem, k + "multipct", 100 * (1 - f1), 100 * e1);
    out.pm(stem, k + "excess", number_at(run, "/dilute_excess/value"),
           number_at(run, "/dilute_excess/error"));
    out.number(stem, k + "Tone", number_at(run, "/plateau_T_k1/value"), 3);
    out.number(stem, k + "missnhydro", number_at(p, "/models/hydro_fit/density"), 2);
    out.number(stem, k + "missThydro", number_at(p, "/models/hydro_fit/temperature"), 2);
    out.number(stem, k + "missnhybrid", number_at(p, "/models/hybrid/density"), 2);
    out.number(stem, k + "missThybrid", number_at(p, "/models/hybrid/temperature"), 2);
    // The hybrid with the plateau the MD follows (footnote 27), and hydrodynamics at the one C.
    out.number(stem, k + "missnhybridfn", number_at(p, "/models/hybrid_footnote27/density"), 2);
    out.number(stem, k + "missThybridfn", number_at(p, "/models/hybrid_footnote27/temperature"), 2);
    out.number(stem, k + "missnhydroC", number_at(p, "/models/hydro_release_C/density"), 2);
    out.number(stem, k + "missThydroC", number_at(p, "/models/hydro_release_C/temperature"), 2);
    out.number(stem, k + "C", number_at(p, "/models/hydro_fit/C/value"), 2);
  }
  out.set(stem, "disagreeat", disagree.empty() ? "none" : latex_join(disagree));
  out.set(stem, "halves", halves.empty() ? "none" : latex_join(halves));
  out.set(stem, "fluidization", fluids.empty() ? "none" : latex_join(fluids));
  out.exact(stem, "halvescount", static_cast<double>(halves.size()));
  out.exact(stem, "fluidcount", static_cast<double>(fluids.size()));
}

}  // namespace knudsen::report
