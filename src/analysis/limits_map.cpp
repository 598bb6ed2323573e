#include "analysis/limits_map.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "analysis/measures.h"
#include "analysis/run_data.h"
#include "common/error.h"
#include "common/json_file.h"
#include "common/number_text.h"
#include "common/output.h"
#include "observers/cluster_state.h"
#include "runs/gas_statistics.h"
#include "runs/result_json.h"
#include "runs/standard_error.h"
#include "runs/summaries.h"

namespace knudsen::analysis {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

nlohmann::json estimate_json(double value, double error, bool converged, const std::string& why) {
  nlohmann::json j = {
      {"value", number_or_null(value)}, {"error", number_or_null(error)}, {"converged", converged}};
  if (!converged && !why.empty()) j["not_converged_because"] = why;
  return j;
}
nlohmann::json estimate_json(const Estimate& e) {
  return estimate_json(e.value, e.err, e.converged, e.why);
}

// A run that could not be made leaves {"failed": message} in its place.
std::string failure_of(const std::string& path) {
  if (!std::filesystem::exists(path)) throw MissingFile("map: " + path + " does not exist");
  const nlohmann::json j = read_json_file(path, "sweep run");
  return j.contains("failed") ? j.at("failed").get<std::string>() : "";
}

// The time fractions at k = 1, k = 2 and k >= 3, pooled over replicas, each with the replicas'
// standard error and the concentration test.
// The time at k >= 2 is made of episodes, rare and long (runs/gas_statistics.h): fewer than
// kMinEpisodes of them and the replicas' scatter does not know the fractions' error.
constexpr double kMinEpisodes = 10;

nlohmann::json k_fractions(const std::vector<runs::ReplicaRecord>& records, double episodes) {
  std::vector<std::vector<runs::ReplicaValue>> per(3);
  double time = 0;
  std::vector<double> pooled(3, 0);
  for (const auto& r : records) {
    const auto& g = r.gas;
    if (!(g.time > 0) || g.time_at_k.empty()) continue;
    double at[3] = {g.time_at_k[0], g.time_at_k.size() > 1 ? g.time_at_k[1] : 0, 0};
    for (std::size_t k = 2; k < g.time_at_k.size(); ++k) at[2] += g.time_at_k[k];
    // Fractions of the sampled time: each sample stands for the interval before it, so the
    // samples' total can pass the averaged time by an interval (a share of 1.0007 otherwise).
    const double sampled = at[0] + at[1] + at[2];
    if (!(sampled > 0)) continue;
    for (int q = 0; q < 3; ++q) {
      runs::ReplicaValue v;
      v.value = at[q] / sampled;
      v.weight = sampled;
      v.index = static_cast<int>(per[q].size());
      per[q].push_back(v);
      pooled[q] += at[q];
    }
    time += sampled;
  }
  nlohmann::json out;
  const char* names[3] = {"k1", "k2", "k3plus"};
  for (int q = 0; q < 3; ++q) {
    const auto& v = per[q];
    std::vector<double> values;
    for (const auto& x : v) values.push_back(x.value);
    runs::Summary s;
    s.value = time > 0 ? pooled[q] / time : kNaN;
    s.error = runs::standard_error(values);
    s.converged = v.size() >= 2;
    if (v.size() < 2) s.reasons.push_back("fewer than two replicas");
    if (v.size() >= 2) runs::require_no_concentration(s, v);
    if (episodes < kMinEpisodes)
      s.refuse(std::to_string(static_cast<long long>(episodes)) +
               " multi-commuter episodes, fewer than " +
               std::to_string(static_cast<int>(kMinEpisodes)));
    out[names[q]] = estimate_json(s.value, s.error, s.converged, s.reason());
  }
  return out;
}

// A start's state and the share of the time the paper's picture holds, one rod in the gas
// beside a cluster: a fluidized run has no cluster, and its gas count (gaps above a tenth of the
// free length) says nothing, so its share is 0.
void judge_start(nlohmann::json& j, int N) {
  const double k1 = number_at(j, "/gas/k1/value");
  j["state"] = state_of(number_at(j, "/dilute_excess/value"), std::isfinite(k1) ? k1 : 0, N);
  j["one_commuter_share"] = j["state"] == "fluidized" ? 0.0 : k1;
}

// Whether the starts of a point agree, its status and its state.
void decide_point(nlohmann::json& pj, std::size_t starts) {
  std::vector<const nlohmann::json*> made;
  for (const auto& [k, st] : pj["starts"].items())
    if (!st.contains("failed")) made.push_back(&st);
  const nlohmann::json& ref = *made.front();
  bool agree = true, resolved = true;
  for (const auto* op : made) {
    const auto& o = *op;
    resolved = resolved && o["relaxation"]["resolved"].get<bool>();
    if (o["state"] != ref["state"]) agree = false;
    const double a = number_at(o, "/gas/k1/value"), b = number_at(ref, "/gas/k1/value");
    const double ea = number_at(o, "/gas/k1/error"), eb = number_at(ref, "/gas/k1/error");
    const double tol = std::max(
        kStartsDiffer, 3 * std::hypot(std::isfinite(ea) ? ea : 0, std::isfinite(eb) ? eb : 0));
    if (!(std::abs(a - b) <= tol)) agree = false;
  }
  pj["agree"] = made.size() == starts && agree;
  pj["status"] = made.size() < starts ? "a start failed"
                 : agree              ? (resolved ? "relaxed" : "agree, relaxation unresolved")
                 : resolved           ? "two coexisting states"
                                      : "not relaxed";
  pj["state"] = agree ? ref["state"] : nlohmann::json("undecided");
}

nlohmann::json start_json(const std::string& stem, const std::string& start) {
  nlohmann::json j;
  const std::string relax = stem + "-relaxation.json", run = stem + ".json";
  const std::string relax_failed = failure_of(stem + "-relax.json");
  if (!relax_failed.empty()) return {{"failed", relax_failed}};
  const nlohmann::json rel = read_json_file(relax, "relaxation");
  j["relaxation"] = {{"transient_needed_t0", rel.value("transient_needed_t0", nlohmann::json())},
                     {"slowest", rel.value("slowest", std::string())}};
  const std::string failed = failure_of(run);
  if (!failed.empty()) {
    j["failed"] = failed;
    return j;
  }
  // One parse of the run (some MB) for its bits, its profiles and its records.
  const nlohmann::json raw = read_json_file(run, "sweep run");
  // What a later binary must make again: the first replica's state when its transient ended.
  nlohmann::json params;
  for (const char* k :
       {"N", "L", "d", "e", "T0", "init", "transient", "seed", "bin", "tc", "observe"})
    params[k] = raw.at("meta").at("params").at(k);
  j["bits"] = {{"replica", raw.at("replicas").at(0).at("index")},
               {"fingerprint", raw.at("replicas").at(0).at("fingerprint").at("transient_end")},
               {"params", params}};
  const MdResult m = runs::md_result_from_json(raw, run, runs::MdContent::Profiles);
  const auto records = runs::md_result_from_json(raw, run, runs::MdContent::Records).records;
  const auto& meta = m.meta;
  j["start"] = start;
  j["transient_t0"] = meta.at("params").at("transient");
  // Resolved: the relaxation's own rule asked for a finite transient within its run's length.
  const auto& need = j["relaxation"]["transient_needed_t0"];
  const nlohmann::json relax_meta =
      read_json_file(stem + "-relax.json", "relaxation run").at("meta");
  const nlohmann::json pilot_meta = read_json_file(stem + "-pilot.json", "sweep run").at("meta");
  const double relax_len = relax_meta.at("averaged_time_per_replica_t0").get<double>();
  j["relaxation"]["run_t0"] = relax_len;
  j["relaxation"]["resolved"] = need.is_number() && need.get<double>() <= relax_len;
  j["averaged_time_per_replica_t0"] = meta.at("averaged_time_per_replica_t0");
  j["collisions"] = meta.at("collisions");
  j["cpu_seconds"] = meta.at("cpu_seconds");
  // The binaries that made this start's runs and their CPU (provenance; the pilot's and the
  // relaxation's too).
  std::vector<std::string> versions;
  double cpu = meta.at("cpu_seconds").get<double>();
  for (const nlohmann::json* run_meta : {&pilot_meta, &relax_meta, &meta}) {
    if (run_meta != &meta) cpu += run_meta->at("cpu_seconds").get<double>();
    const std::string v = run_meta->at("version").get<std::string>();
    if (std::find(versions.begin(), versions.end(), v) == versions.end()) versions.push_back(v);
  }
  j["versions"] = versions;
  j["cpu_seconds_with_pilot_and_relaxation"] = cpu;
  j["argv"] = meta.at("argv");
  const std::string reason = meta.at("stop").at("reason").get<std::string>();
  j["stop"] = reason;
  j["stopped_by"] = reason.rfind("target", 0) == 0          ? "target error"
                    : reason.rfind("collision cap", 0) == 0 ? "CPU cap (collisions)"
                    : reason.rfind("max-duration", 0) == 0  ? "max-duration"
                                                            : reason;
  const auto gs = runs::gas_statistics(records);
  const auto dist = runs::gas_episode_distributions(gs);
  const double episodes = static_cast<double>(gs.episodes.size() + gs.episodes_dropped);
  const nlohmann::json k = k_fractions(records, episodes);
  j["gas"] = k;
  j["episodes"] = {
      {"count", episodes},
      {"rate_per_t0", estimate_json(gs.time > 0 ? episodes / gs.time : kNaN,
                                    gs.time > 0 ? std::sqrt(episodes) / gs.time : kNaN,
                                    episodes >= kMinEpisodes, "fewer than 10 episodes")},
      {"mean_lifetime_t0",
       estimate_json(dist.closed > 0 ? dist.mean_duration : kNaN,
                     dist.closed > 0 ? dist.mean_duration / std::sqrt(dist.closed) : kNaN,
                     dist.closed >= kMinEpisodes, "fewer than 10 closed episodes")}};
  const double nK = commuter_centre_density(m.sys);
  const Estimate n = md_summary(m, "dilute_n"), T = md_summary(m, "plateau_T");
  const runs::OneCommuter one = runs::one_commuter(records, m.sys, m.bin * m.sys.d);
  j["dilute_n"] = estimate_json(n);
  j["dilute_n_k1"] = estimate_json(one.n.value, one.n.error, one.n.converged, one.n.reason());
  j["dilute_excess"] = estimate_json(n.value / nK - 1, n.err / nK, n.converged, n.why);
  j["dilute_excess_k1"] =
      estimate_json(one.n.value / nK - 1, one.n.error / nK, one.n.converged, one.n.reason());
  j["plateau_T"] = estimate_json(T);
  j["plateau_T_k1"] = estimate_json(one.T.value, one.T.error, one.T.converged, one.T.reason());
  const double a = footnote27_temperature(m.sys);
  j["footnote27"] = {{"a", a}, {"half_one_plus_a2", (1 + a * a) / 2}};
  j["spread_S"] = estimate_json(md_summary(m, "spread_S"));
  judge_start(j, m.sys.N);
  return j;
}

// How far a model misses the MD profile: density, the share of the rods misplaced,
// ∫|ñ_model - ñ_MD| dx̃ / (2N); temperature, the root mean square of T̃_model - T̃_MD over the MD
// bins with a temperature.
nlohmann::json miss(const MdResult& m, const ModelData& model) {
  double dn = 0, dT = 0;
  int bins = 0;
  for (std::size_t i = 0; i < m.x.size(); ++i) {
    dn += std::abs(interpolate(model.x, model.n, m.x[i]) - m.n[i]) * m.bin;
    if (!std::isfinite(m.T[i])) continue;
    const double d = interpolate(model.x, model.T, m.x[i]) - m.T[i];
    dT += d * d;
    ++bins;
  }
  return {{"density", dn / (2 * static_cast<double>(m.sys.N))},
          {"temperature", bins > 0 ? std::sqrt(dT / bins) : kNaN}};
}

nlohmann::json models_json(const std::string& runs, const std::string& point,
                           const std::string& md_path) {
  nlohmann::json j;
  const MdResult m = load_md(md_path);
  const struct {
    const char* key;
    const char* file;
  } models[] = {{"hydro_fit", "hydro-fit"}, {"hydro_release_C", "hydro-C"}, {"hybrid", "hybrid"}};
  for (const auto& mo : models) {
    const std::string path = runs + "/" + point + "-" + mo.file + ".json";
    const std::string failed = failure_of(path);
    if (!failed.empty()) {
      j[mo.key] = {{"failed", failed}};
      continue;
    }
    const ModelData d = load_model(path);
    nlohmann::json o = miss(m, d);
    if (std::string(mo.key) != "hybrid") o["spread_S"] = number_or_null(model_spread(d));
    if (std::string(mo.key) == "hydro_fit") {
      o["C"] = estimate_json(fitted_C(d));
      // A fit that ran to its bracket's bound found no C: no value to map.
      const std::string bound = fit_at_bound(d);
      if (!bound.empty()) o["C"] = {{"value", nullptr}, {"at_bound", bound}, {"converged", false}};
    }
    if (std::string(mo.key) == "hydro_release_C") o["C"] = d.meta.at("params").at("C");
    j[mo.key] = o;
  }
  return j;
}

}  // namespace

std::string state_of(double dilute_excess, double k1, int N) {
  if (dilute_excess > 2 * observers::ClusterState::kSlack * (N - 1)) return "fluidized";
  return k1 >= kOneCommuterShare ? "one commuter" : "several commuters";
}

nlohmann::json map_boundaries(const nlohmann::json& points) {
  nlohmann::json out = nlohmann::json::array();
  std::vector<long long> Ns;
  for (const auto& p : points)
    if (std::find(Ns.begin(), Ns.end(), p["N"].get<long long>()) == Ns.end())
      Ns.push_back(p["N"].get<long long>());
  auto ne = [](const nlohmann::json* p) { return (*p)["N_epsilon"].get<double>(); };
  for (long long N : Ns) {
    std::vector<const nlohmann::json*> row;
    for (const auto& pj : points)
      if (pj["N"] == N) row.push_back(&pj);
    std::sort(row.begin(), row.end(), [&](auto* a, auto* b) { return ne(a) < ne(b); });
    nlohmann::json b = {{"N", N}, {"half_one_commuter", nlohmann::json::array()}};
    // The share of each start's run, NaN where that start has none.
    auto share = [](const nlohmann::json* p, const std::string& start) {
      if (!p->contains("starts") || !(*p)["starts"].contains(start)) return kNaN;
      return number_at((*p)["starts"][start], "/one_commuter_share");
    };
    std::vector<std::string> starts;
    for (const auto* p : row)
      if (p->contains("starts"))
        for (const auto& [k, v] : (*p)["starts"].items())
          if (std::find(starts.begin(), starts.end(), k) == starts.end()) starts.push_back(k);
    for (const auto& st : starts) {
      std::vector<const nlohmann::json*> ok;
      for (const auto* p : row)
        if (std::isfinite(share(p, st))) ok.push_back(p);
      for (std::size_t i = 0; i + 1 < ok.size(); ++i) {
        const double fa = share(ok[i], st), fb = share(ok[i + 1], st);
        if ((fa - 0.5) * (fb - 0.5) > 0 || fa == fb) continue;
        const double xa = std::log(ne(ok[i])), xb = std::log(ne(ok[i + 1]));
        b["half_one_commuter"].push_back(
            {{"start", st},
             {"N_epsilon", std::exp(xa + (0.5 - fa) / (fb - fa) * (xb - xa))},
             {"lo", ne(ok[i])},
             {"hi", ne(ok[i + 1])},
             {"falling", fb < fa}});
      }
    }
    // Fluidization from both starts: the largest N epsilon at which a start ends fluidized, and
    // the next point at which every start ran and none did; epsilon_crit lies between.
    auto fluid = [](const nlohmann::json* p) {
      if (!p->contains("starts")) return false;
      for (const auto& [k, v] : (*p)["starts"].items())
        if (v.value("state", "") == "fluidized") return true;
      return false;
    };
    auto clustered = [](const nlohmann::json* p) {
      if (!p->contains("starts") || (*p)["starts"].empty()) return false;
      for (const auto& [k, v] : (*p)["starts"].items())
        if (!v.contains("state") || v["state"] == "fluidized") return false;
      return true;
    };
    b["fluidization"] = nullptr;
    std::size_t last = row.size();
    for (std::size_t i = 0; i < row.size(); ++i)
      if (fluid(row[i])) last = i;
    if (last < row.size()) {
      nlohmann::json f = {{"N_epsilon_fluid", ne(row[last])}, {"epsilon_fluid", ne(row[last]) / N}};
      for (std::size_t i = last + 1; i < row.size(); ++i)
        if (clustered(row[i])) {
          f["N_epsilon_clustered"] = ne(row[i]);
          f["epsilon_clustered"] = ne(row[i]) / N;
          break;
        }
      b["fluidization"] = f;
    }
    b["starts_disagree"] = nlohmann::json::array();
    // Points where every start ran and the starts disagree (not those where a start failed).
    for (const auto* p : row)
      if (p->contains("agree") && !(*p)["agree"].get<bool>() &&
          p->value("status", "") != "a start failed")
        b["starts_disagree"].push_back(ne(p));
    out.push_back(b);
  }
  return out;
}

nlohmann::json limits_map(const runs::Sweep& s, const std::string& dir,
                          const nlohmann::json& published) {
  nlohmann::json map;
  map["sweep"] = s.name;
  map["base"] = s.base;
  map["criteria"] = {
      {"state",
       "fluidized: the dilute window's density exceeds one rod over the free length, 1/(L/d - "
       "N), by more than 2 slack (N - 1) rods (slack = " +
           number_text(observers::ClusterState::kSlack) +
           " of x1, the one-commuter state's slack read from the configuration: rods spread "
           "over the free length that put the cluster's mean distance from its packed places "
           "beyond it); else one commuter if the time fraction with k = 1 is at least " +
           number_text(kOneCommuterShare) + "; else several commuters"},
      {"agree", "the starts give the same state and k = 1 fractions within 3 combined errors or " +
                    std::to_string(kStartsDiffer)},
      {"miss",
       "density: the share of the rods misplaced, integral of |n_model - n_MD| dx over 2N; "
       "temperature: rms of T_model - T_MD over the MD bins (T in T0)"}};
  map["left_out"] = s.left_out;
  map["points"] = nlohmann::json::array();
  const std::string runs = dir + "/runs";
  const auto taken = runs::published_points(s, published);
  for (const auto& p : s.points) {
    if (std::count(taken.begin(), taken.end(), p.name)) {
      for (const auto& q : published.at("points"))
        if (q.at("name") == p.name) map["points"].push_back(q);
      auto& q = map["points"].back();
      q["source"] = "release";
      // Judged again by this map's criteria, from the digests the published map holds.
      bool any = false;
      for (auto& [k, st] : q["starts"].items())
        if (!st.contains("failed")) {
          judge_start(st, p.N);
          any = true;
        }
      if (any) decide_point(q, s.starts.size());
      continue;
    }
    nlohmann::json pj = {{"name", p.name},
                         {"key", runs::point_key(s, p)},
                         {"source", "run"},
                         {"N", p.N},
                         {"e", p.e},
                         {"L", p.L},
                         {"N_epsilon", p.N_epsilon()},
                         {"epsilon", 1 - p.e * p.e}};
    std::vector<nlohmann::json> made;
    for (const auto& st : s.starts) {
      pj["starts"][st] = start_json(runs + "/" + p.name + "-" + st, st);
      if (!pj["starts"][st].contains("failed")) made.push_back(pj["starts"][st]);
    }
    if (made.empty()) {
      bool collapse = false;
      for (const auto& [k, st] : pj["starts"].items())
        collapse =
            collapse || st.value("failed", "").find("inelastic collapse") != std::string::npos;
      pj["status"] = "failed";
      pj["state"] = collapse ? "collapse" : "failed";
      map["points"].push_back(pj);
      continue;
    }
    decide_point(pj, s.starts.size());
    const nlohmann::json& ref = made.front();
    const std::string first = runs + "/" + p.name + "-" + ref["start"].get<std::string>() + ".json";
    pj["models_against"] = ref["start"];
    pj["models"] = models_json(runs, p.name, first);
    map["points"].push_back(pj);
  }

  map["boundaries"] = map_boundaries(map["points"]);
  return map;
}

MapTally map_tally(const nlohmann::json& map) {
  MapTally t;
  auto widen = [](std::pair<double, double>& r, double v) {
    r.first = std::isnan(r.first) ? v : std::min(r.first, v);
    r.second = std::isnan(r.second) ? v : std::max(r.second, v);
  };
  for (const auto& p : map["points"]) {
    ++t.points;
    const std::string s = p["state"].get<std::string>();
    const bool one_failed = p.value("status", "") == "a start failed";
    t.one_start += one_failed;
    if (one_failed) continue;
    t.one_commuter += s == "one commuter";
    t.several += s == "several commuters";
    t.fluidized += s == "fluidized";
    t.undecided += s == "undecided";
    t.failed += s == "failed";
    t.collapse += s == "collapse";
    t.from_release += p.value("source", "") == "release";
    t.agree += p.value("agree", false);
    for (const auto& [k, st] : p["starts"].items()) {
      if (st.contains("cpu_seconds_with_pilot_and_relaxation"))
        t.cpu_seconds += st["cpu_seconds_with_pilot_and_relaxation"].get<double>();
      t.by_target += st.value("stopped_by", "") == "target error";
      t.by_cap += st.value("stopped_by", "") == "CPU cap (collisions)";
      if (!st.contains("averaged_time_per_replica_t0")) continue;
      const double a = st["averaged_time_per_replica_t0"].get<double>();
      if (st.value("stopped_by", "") == "max-duration") widen(t.max_duration, a);
      widen(t.averaging_by_N.try_emplace(p["N"].get<long long>(), kNaN, kNaN).first->second, a);
    }
  }
  t.left_out = static_cast<int>(map["left_out"].size());
  return t;
}

}  // namespace knudsen::analysis
