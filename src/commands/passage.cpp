// knudsen passage: the clustering times of md runs from the homogeneous start (meta.state,
// observers/cluster_state.h), scene by scene, as a JSON table and the report's numbers. A run
// still going is read from its result after the last completed round (md --partial) and marked
// as running; its censored replicas give lower bounds only.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <sstream>

#include "common/command.h"
#include "common/error.h"
#include "common/json_file.h"
#include "common/number_list.h"
#include "common/output.h"
#include "common/params.h"
#include "report/latex_numbers.h"
#include "runs/first_passage.h"
#include "runs/gas_statistics.h"
#include "runs/result_json.h"

namespace knudsen {
namespace {

using report::latex_exact;
using report::latex_number;

nlohmann::json summary_json(const runs::Summary& s) {
  nlohmann::json j = {{"value", s.value}, {"error", s.error}, {"converged", s.converged}};
  if (!s.converged) j["not_converged_because"] = s.reason();
  return j;
}

// A run's state after clustering (runs::after_clustering), or, for a reference run from the
// packed start (`whole`), over its whole averaging with the same definitions.
nlohmann::json state_after(const nlohmann::json& j, const std::string& path, bool whole) {
  const auto md = runs::md_result_from_json(j, path, runs::MdContent::Records);
  const double bin = j.at("meta").at("params").at("bin").get<double>();
  if (whole) {
    const auto h = runs::high_fraction(runs::gas_statistics(md.records));
    nlohmann::json out = {{"high_fraction", {{"value", h.value}, {"error", h.error}}}};
    for (const char* name : {"dilute_n", "plateau_T", "spread_S"})
      out[name] = summary_json(runs::observable_summary(md.records, md.sys, bin, name));
    return out;
  }
  const auto a = runs::after_clustering(md.records, md.sys, bin);
  if (a.replicas == 0) return {{"replicas", 0}};
  return {{"replicas", a.replicas},
          {"time_t0", a.time_t0},
          {"dilute_n", summary_json(a.dilute_n)},
          {"plateau_T", summary_json(a.plateau_T)},
          {"spread_S", summary_json(a.spread_S)},
          {"high_fraction_bracket", {a.high_lo, a.high_hi}}};
}

// One scene's run: its finished result, or else the result so far.
nlohmann::json scene_row(const std::string& dir, const std::string& scene) {
  const std::string done = dir + "/" + scene + ".json",
                    partial = dir + "/" + scene + "-partial.json";
  const bool finished = std::filesystem::exists(done);
  if (!finished && !std::filesystem::exists(partial)) {
    // Started (it has a checkpoint) but no round completed yet, or not started.
    return {{"scene", scene},
            {"finished", false},
            {"started", std::filesystem::exists(dir + "/" + scene + ".ckpt")}};
  }
  const nlohmann::json j = read_json_file(finished ? done : partial, "md result");
  try {
    const auto& m = j.at("meta");
    const auto& st = m.at("state");
    const auto& c = st.at("clustering");
    const double t0_total = m.at("averaged_time_t0").get<double>();
    double shortest = std::numeric_limits<double>::infinity(), longest = 0;
    nlohmann::json replicas = nlohmann::json::array();
    for (const auto& r : j.at("replicas")) {
      const auto& s = r.at("state");
      const double t = s.at("time_t0").get<double>();
      shortest = std::min(shortest, t);
      longest = std::max(longest, t);
      replicas.push_back({{"index", r.at("index")},
                          {"observed_t0", t},
                          {"clustering", s.at("clustering")},
                          {"last_state", s.at("last_state")}});
    }
    // What is left: a replica runs to the budget, or to after-clustering beyond its clustering
    // time, at the CPU per t0 its run has cost so far (transient included).
    const auto& params = m.at("params");
    const double budget = params.at("max-duration").get<double>();
    const double after = params.value("after-clustering", nlohmann::json()).is_number()
                             ? params.at("after-clustering").get<double>()
                             : budget;
    const double rate = m.at("cpu_seconds").get<double>() / t0_total;
    double left_t0 = 0, longest_left = 0;
    for (auto& r : replicas) {
      const auto& c = r["clustering"];
      const double to =
          c.at("seen").get<bool>() ? std::min(budget, c.at("t0").get<double>() + after) : budget;
      const double left = std::max(0.0, to - r["observed_t0"].get<double>());
      r["left_t0"] = left;
      left_t0 += left;
      longest_left = std::max(longest_left, left);
    }
    const auto& f = st.at("time_fraction");
    return {{"scene", scene},
            {"finished", finished},
            {"stop", m.at("stop").at("reason")},
            {"version", m.at("version")},
            {"N", m.at("params").at("N")},
            {"e", m.at("params").at("e")},
            {"init", m.at("params").at("init")},
            {"replicas", st.at("replicas")},
            {"clustering", c},
            {"escape", st.at("escape")},
            {"observed_t0", {{"shortest", shortest}, {"longest", longest}, {"total", t0_total}}},
            {"time_fraction", f},
            {"cpu_seconds", m.at("cpu_seconds")},
            {"cpu_seconds_per_t0", m.at("cpu_seconds").get<double>() / t0_total},
            {"per_replica", replicas},
            {"after_clustering", state_after(j, finished ? done : partial, false)},
            {"plan",
             {{"budget_t0", budget},
              {"after_clustering_t0", after},
              {"left_t0", left_t0},
              {"cpu_hours_left", left_t0 * rate / 3600},
              {"longest_replica_cpu_hours_left", longest_left * rate / 3600},
              {"method",
               "each replica to the budget, or to after-clustering beyond its clustering time, "
               "at the CPU per t0 of the run so far"}}}};
  } catch (const nlohmann::json::exception& e) {
    throw UsageError((finished ? done : partial) +
                     ": not an md result with the state of its rods (" + e.what() + ")");
  }
}

// tau_c as the report gives it: the median with its interval, or the bound it exceeds.
std::string tau_text(const nlohmann::json& c) {
  if (c.at("known").get<bool>()) {
    const auto& i = c.at("interval_95_t0");
    return "$" + latex_number(c.at("median_t0").get<double>(), 2) + "$ [$" +
           latex_number(i.at(0).get<double>(), 2) + "$, " +
           (i.at(1).is_null() ? std::string("open")
                              : "$" + latex_number(i.at(1).get<double>(), 2) + "$") +
           "]";
  }
  return "$>" + latex_number(c.at("median_exceeds_t0").get<double>(), 2) + "$";
}

int run_passage(const Params& p, int argc, char** argv) {
  const std::string allowed = "a comma-separated list of scene names";
  std::vector<std::string> scenes;
  {
    std::stringstream in(p.text("scenes"));
    for (std::string s; std::getline(in, s, ',');) {
      require(!s.empty(), "scenes", allowed, "\"" + p.text("scenes") + "\"");
      scenes.push_back(s);
    }
  }
  require(!scenes.empty(), "scenes", allowed, "\"\"");
  require(p.integer("cores") >= 1 && p.integer("cores") <= 1000000, "cores", "in [1, 1e6]",
          std::to_string(p.integer("cores")));
  const std::string out = p.text("out");
  check_writable(out, "--out");
  if (p.has("numbers")) check_writable(p.text("numbers"), "--numbers");
  nlohmann::json j;
  j["meta"] = provenance("passage", p, argc, argv);
  j["scenes"] = nlohmann::json::array();
  require(std::filesystem::is_directory(p.text("dir")), "dir", "a directory of md runs",
          p.text("dir"));
  bool any = false;
  for (const auto& s : scenes) {
    j["scenes"].push_back(scene_row(p.text("dir"), s));
    auto& row = j["scenes"].back();
    any = any || row.contains("clustering");
    // The reference run of the scene (the release's, from the packed start), where one is given
    // and the scene has clustered replicas to compare with it.
    if (!p.has("reference") || !row.contains("after_clustering") ||
        row["after_clustering"]["replicas"] == 0)
      continue;
    std::string ref = p.text("reference");
    const auto at = ref.find('%');
    require(at != std::string::npos, "reference", "a path with % for the scene's name",
            p.text("reference"));
    ref.replace(at, 1, s);
    if (!std::filesystem::exists(ref)) throw MissingFile("parameter reference: no " + ref);
    const nlohmann::json rj = read_json_file(ref, "md result");
    // A reference needs the replicas' scatter for its errors (runs/summaries.h).
    if (rj.at("replicas").size() < 2) {
      row["reference_left_out"] = ref + ": fewer than two replicas";
      continue;
    }
    row["reference"] = state_after(rj, ref, true);
    row["reference"]["path"] = ref;
  }
  require(any, "scenes",
          "names of which at least one has a result (SCENE.json or "
          "SCENE-partial.json) in --dir",
          p.text("scenes"));
  write_file_atomically(out, dump_json(j));
  // The plan, as make plan prints one: what is left, and the wall time on `cores` cores with each
  // replica on a core of its own (md --threads on resume).
  double total = 0, longest = 0;
  std::printf("%-14s %8s %10s %12s %16s\n", "scene", "done", "t0 left", "CPU h left",
              "longest replica");
  for (const auto& r : j["scenes"]) {
    if (!r.contains("plan")) {
      std::printf("%-14s %8s %10s %12s %16s\n", r["scene"].get<std::string>().c_str(), "-",
                  "unknown", "unknown", "unknown");
      continue;
    }
    const auto& pl = r["plan"];
    total += pl["cpu_hours_left"].get<double>();
    longest = std::max(longest, pl["longest_replica_cpu_hours_left"].get<double>());
    std::printf("%-14s %8s %10.3g %12.3g %16.3g\n", r["scene"].get<std::string>().c_str(),
                r["finished"].get<bool>() ? "yes" : "no", pl["left_t0"].get<double>(),
                pl["cpu_hours_left"].get<double>(),
                pl["longest_replica_cpu_hours_left"].get<double>());
  }
  const double cores = static_cast<double>(p.integer("cores"));
  std::printf(
      "total: %.3g CPU hours left; on %g cores at least %.3g h of wall time (the longest "
      "replica, or the total over the cores)\n",
      total, cores, std::max(longest, total / cores));
  if (p.has("numbers")) {
    report::LatexNumbers n;
    const std::string stem = p.text("stem");
    require(!stem.empty() && report::latex_key(stem) == stem, "stem",
            "letters and digits (the first argument of \\kn)", "\"" + stem + "\"");
    std::string table;
    int finished = 0;
    for (const auto& r : j["scenes"]) {
      const std::string k = report::latex_key(r["scene"].get<std::string>());
      if (!r.contains("clustering")) {
        table += "\\texttt{" + report::latex_text(r["scene"].get<std::string>()) +
                 "} & \\multicolumn{12}{l}{" +
                 (r["started"].get<bool>() ? "started; no round completed yet" : "not started") +
                 "} \\\\\n";
        n.set(stem, k + "tau", "\\text{n/a}");
        continue;
      }
      const auto& f = r["time_fraction"];
      auto pct = [&](const char* key) {
        return f[key].is_null() ? std::string("\\text{n/a}")
                                : latex_number(100 * f[key].get<double>(), 3);
      };
      const double fluid = (f["dense_fluid"].is_null() ? 0.0 : f["dense_fluid"].get<double>()) +
                           (f["dilute_fluid"].is_null() ? 0.0 : f["dilute_fluid"].get<double>());
      n.set(stem, k + "tau", tau_text(r["clustering"]));
      n.set(stem, k + "escape",
            r["escape"]["replicas"].get<int>() > 0 ? tau_text(r["escape"]) : "\\text{n/a}");
      n.set(stem, k + "one", pct("one_commuter"));
      n.exact(stem, k + "seen", r["clustering"]["seen"].get<double>());
      n.exact(stem, k + "replicas", r["replicas"].get<double>());
      n.number(stem, k + "shortest", r["observed_t0"]["shortest"].get<double>(), 2);
      n.number(stem, k + "longest", r["observed_t0"]["longest"].get<double>(), 2);
      n.number(stem, k + "cpupert0", r["cpu_seconds_per_t0"].get<double>(), 2);
      finished += r["finished"].get<bool>();
      table +=
          "\\texttt{" + report::latex_text(r["scene"].get<std::string>()) + "} & $" +
          latex_exact(r["N"].get<double>()) + "$ & $" + latex_exact(r["e"].get<double>()) +
          "$ & $" + latex_exact(r["clustering"]["seen"].get<double>()) + "/" +
          latex_exact(r["replicas"].get<double>()) + "$ & " + tau_text(r["clustering"]) + " & " +
          (r["escape"]["replicas"].get<int>() > 0 ? tau_text(r["escape"]) : std::string("--")) +
          " & $" + latex_number(r["observed_t0"]["shortest"].get<double>(), 2) + "$ & $" +
          pct("one_commuter") + "$ & $" + pct("gas_beside_cluster") + "$ & $" +
          latex_number(100 * fluid, 3) + "$ & $" + latex_number(r["cpu_seconds"].get<double>(), 2) +
          "$ & $" + latex_number(r["cpu_seconds_per_t0"].get<double>(), 2) + "$ & " +
          (r["finished"].get<bool>() ? "done" : "running") + " \\\\\n";
    }
    // After clustering against the reference: each quantity, the reference's, and their
    // difference in combined errors.
    std::string after;
    for (const auto& r : j["scenes"]) {
      if (!r.contains("reference")) continue;
      const auto& a = r["after_clustering"];
      const auto& ref = r["reference"];
      after += "\\texttt{" + report::latex_text(r["scene"].get<std::string>()) + "} & $" +
               latex_exact(a["replicas"].get<double>()) + "$ & $" +
               latex_number(a["time_t0"].get<double>(), 2) + "$";
      for (const char* q : {"dilute_n", "plateau_T", "spread_S"}) {
        const double va = a[q]["value"].get<double>(), ea = a[q]["error"].get<double>();
        const double vr = ref[q]["value"].get<double>(), er = ref[q]["error"].get<double>();
        const double z = (va - vr) / std::hypot(ea, er);
        after += " & $" + report::latex_pm(va, ea) + "$ & $" + report::latex_pm(vr, er) + "$ & $" +
                 (std::isfinite(z) ? latex_number(z, 2) : std::string("\\text{n/a}")) + "$";
      }
      const auto& h = a["high_fraction_bracket"];
      after += " & $" + latex_number(100 * h[0].get<double>(), 2) + "$--$" +
               latex_number(100 * h[1].get<double>(), 2) + "$ & $" +
               report::latex_pm(100 * ref["high_fraction"]["value"].get<double>(),
                                100 * ref["high_fraction"]["error"].get<double>()) +
               "$";
      after += " \\\\\n";
    }
    n.set(stem, "aftertable", after.empty() ? "\\multicolumn{14}{l}{none yet} \\\\\n" : after);
    n.set(stem, "table", table);
    n.exact(stem, "scenes", static_cast<double>(scenes.size()));
    n.exact(stem, "finished", finished);
    write_file_atomically(p.text("numbers"), n.text());
  }
  return 0;
}

using K = ParamKind;
const std::vector<ParamSpec> specs = {
    {"dir", K::Text, nullptr, "the runs' directory (results/paper-start)", {}, false, false},
    {"scenes",
     K::Text,
     nullptr,
     "the scenes, comma-separated: DIR/SCENE.json or SCENE-partial.json",
     {},
     false,
     false},
    {"out", K::Text, nullptr, "the table (JSON)", {}, false, false},
    {"numbers", K::Text, nullptr, "the report's numbers (LaTeX)", {}, true, false},
    {"cores", K::Integer, 64, "cores of the plan's wall time", {}, false, false},
    {"stem", K::Text, "paperstart", "the numbers' stem, \\kn{STEM}{...}", {}, false, false},
    {"reference",
     K::Text,
     nullptr,
     "md results to compare the state after clustering with, % standing for the scene's name "
     "(e.g. data/%-paper.json, the release's)",
     {},
     true,
     false}};

const CommandRegistration reg{"passage",
                              "the clustering times of runs from the homogeneous start, per scene",
                              specs, &run_passage};

}  // namespace
}  // namespace knudsen
