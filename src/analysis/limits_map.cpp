#include "analysis/limits_map.h"

#include <algorithm>
#include <array>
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

// A start's passage as JSON: the median (or its lower bound), the relaxation time, the last
// state and the time in each state.
nlohmann::json passage_json(const StartPassage& sp) {
  const auto& m = sp.passage;
  nlohmann::json j = {
      {"question", sp.start == "homogeneous" ? "clustering time tau_c (to one commuter for good)"
                                             : "escape time tau_m (from one commuter for good)"},
      {"replicas", m.replicas},
      {"seen", m.seen},
      {"changed", sp.changed()},
      {"relaxation_t0", sp.relaxation_t0},
      {"last_state", sp.last_state}};
  if (m.known) {
    j["median_t0"] = m.median;
    j["interval_95_t0"] = {m.lower, number_or_null(m.upper)};
  } else {
    j["median_exceeds_t0"] = m.lower_bound;
  }
  for (const auto& [k, v] : sp.time_fraction) j["time_fraction"][k] = number_or_null(v);
  return j;
}

// The passage of a packed start from a run without state records (the release's): a replica
// lasted its run where k = 1 held at least kOneCommuterShare of its time (StartPassage's
// comment), else it escaped at 0.
StartPassage release_passage(const std::vector<runs::ReplicaRecord>& records) {
  StartPassage sp;
  sp.start = "cluster";
  std::vector<runs::Passage> ps;
  for (const auto& r : records) {
    const auto& g = r.gas;
    const double k1 = g.time > 0 && !g.time_at_k.empty() ? g.time_at_k[0] / g.time : 0;
    const bool lasted = k1 >= kOneCommuterShare;
    ps.push_back({lasted ? g.time : 0.0, !lasted});
    ++sp.replicas;
  }
  sp.passage = runs::median_passage(ps);
  sp.relaxation_t0 = observers::ClusterState::kPersist;
  sp.last_state = "one_commuter";
  return sp;
}

nlohmann::json start_json(const std::string& stem, const std::string& start, bool release,
                          StartPassage& sp) {
  nlohmann::json j;
  const std::string run = stem + ".json";
  sp = StartPassage{};
  sp.start = start;
  const std::string failed = failure_of(run);
  if (!failed.empty()) {
    j["failed"] = failed;
    sp.failed = failed;
    sp.collapsed = failed.find("inelastic collapse") != std::string::npos;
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
  j["source"] = release ? "release" : "run";
  j["transient_t0"] = meta.at("params").at("transient");
  j["averaged_time_per_replica_t0"] = meta.at("averaged_time_per_replica_t0");
  j["collisions"] = meta.at("collisions");
  j["cpu_seconds"] = meta.at("cpu_seconds");
  j["versions"] = {meta.at("version")};
  // The release's run cost no CPU here.
  j["cpu_seconds_with_pilot_and_relaxation"] = release ? 0.0 : meta.at("cpu_seconds").get<double>();
  // The release's runs are older than meta.argv and meta.stop: a fixed duration.
  j["argv"] = meta.value("argv", nlohmann::json());
  const std::string reason = meta.contains("stop") ? meta.at("stop").at("reason").get<std::string>()
                                                   : std::string("duration reached");
  j["stop"] = reason;
  j["stopped_by"] = reason.rfind("every replica clustered", 0) == 0 ? "clustered"
                    : reason.rfind("collision cap", 0) == 0         ? "CPU cap (collisions)"
                    : reason.rfind("max-duration", 0) == 0          ? "max-duration"
                                                                    : reason;
  sp = release ? release_passage(records) : start_passage(records, start);
  j["passage"] = passage_json(sp);
  if (release)
    j["passage"]["from"] =
        "the release's run, without state records: the gas count's episodes and k = 1 share";
  // Homogeneous: the state after each replica's clustering time (runs::after_clustering).
  if (start == "homogeneous") {
    const auto a = runs::after_clustering(records, m.sys, m.bin * m.sys.d);
    auto sum = [](const runs::Summary& x) {
      return estimate_json(x.value, x.error, x.converged, x.reason());
    };
    nlohmann::json ac = {{"replicas", a.replicas}, {"time_t0", a.time_t0}};
    if (a.replicas > 0) {
      ac["dilute_n"] = sum(a.dilute_n);
      ac["plateau_T"] = sum(a.plateau_T);
      ac["spread_S"] = sum(a.spread_S);
      ac["k2plus_bracket"] = {a.high_lo, a.high_hi};
      const double nK = commuter_centre_density(m.sys);
      ac["dilute_excess"] = estimate_json(a.dilute_n.value / nK - 1, a.dilute_n.error / nK,
                                          a.dilute_n.converged, a.dilute_n.reason());
    }
    j["after_clustering"] = ac;
  }
  const auto gs = runs::gas_statistics(records);
  const auto dist = runs::gas_episode_distributions(gs);
  const double episodes = static_cast<double>(gs.episodes.size() + gs.episodes_dropped);
  const nlohmann::json k = k_fractions(records, episodes);
  j["gas"] = k;
  // At the release's own points: the map's k >= 2 fraction, read from the release's run, against
  // the release's (meta.gas.time_fraction), within three of the replicas' standard errors
  // (runs::high_fraction) or 1e-9 where they are equal by construction.
  if (release) {
    const double mine = number_at(k, "/k2/value") + number_at(k, "/k3plus/value");
    const auto& tf = meta.at("gas").at("time_fraction");
    const double theirs = 1 - tf.at(0).get<double>();
    const runs::HighFraction h = runs::high_fraction(gs);
    j["release_check"] = {
        {"map_k2plus", mine},
        {"release_k2plus", theirs},
        {"error", number_or_null(h.error)},
        {"agree",
         std::abs(mine - theirs) <= std::max(1e-9, 3 * (std::isfinite(h.error) ? h.error : 0))}};
  }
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

// A start's passage read back from its digest (passage_json), so that a published point is
// judged again by point_verdict without its runs.
StartPassage passage_from_json(const nlohmann::json& pj, const std::string& start) {
  StartPassage sp;
  sp.start = start;
  if (!pj.is_object()) return sp;
  if (pj.contains("failed")) {
    sp.failed = pj["failed"].get<std::string>();
    sp.collapsed = sp.failed.find("inelastic collapse") != std::string::npos;
    return sp;
  }
  if (!pj.contains("passage")) return sp;
  const auto& q = pj["passage"];
  auto& m = sp.passage;
  m.replicas = q.value("replicas", 0);
  m.seen = q.value("seen", 0);
  m.known = q.value("changed", false);
  if (m.known) {
    m.median = q["median_t0"].get<double>();
    m.lower = q["interval_95_t0"][0].get<double>();
    m.upper = q["interval_95_t0"][1].is_number() ? q["interval_95_t0"][1].get<double>()
                                                 : std::numeric_limits<double>::infinity();
  } else {
    m.lower_bound = q.value("median_exceeds_t0", 0.0);
  }
  sp.relaxation_t0 = q.value("relaxation_t0", 0.0);
  sp.last_state = q.value("last_state", std::string());
  if (q.contains("time_fraction"))
    for (const auto& [k, v] : q["time_fraction"].items())
      sp.time_fraction[k] = v.is_number() ? v.get<double>() : kNaN;
  return sp;
}

// A point's verdict from the digests of its starts (point_verdict).
void decide_point(nlohmann::json& pj) {
  const nlohmann::json none;
  auto at = [&](const char* st) -> const nlohmann::json& {
    return pj.contains("starts") && pj["starts"].contains(st) ? pj["starts"][st] : none;
  };
  const PointVerdict v = point_verdict(passage_from_json(at("homogeneous"), "homogeneous"),
                                       passage_from_json(at("cluster"), "cluster"));
  pj["verdict"] = v.verdict;
  pj["state"] = v.state;
  pj["why"] = v.why;
  pj["agree"] = v.verdict == "one steady state";
  pj["status"] = v.verdict;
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
  } models[] = {{"hydro_fit", "hydro-fit"},
                {"hydro_release_C", "hydro-C"},
                {"hybrid", "hybrid"},
                {"hybrid_footnote27", "hybrid-footnote"}};
  for (const auto& mo : models) {
    const std::string path = runs + "/" + point + "-" + mo.file + ".json";
    const std::string failed = failure_of(path);
    if (!failed.empty()) {
      j[mo.key] = {{"failed", failed}};
      continue;
    }
    const ModelData d = load_model(path);
    nlohmann::json o = miss(m, d);
    if (std::string(mo.key).rfind("hybrid", 0) != 0)
      o["spread_S"] = number_or_null(model_spread(d));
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

StartPassage start_passage(const std::vector<runs::ReplicaRecord>& records,
                           const std::string& start) {
  using C = observers::ClusterState;
  StartPassage sp;
  sp.start = start;
  std::vector<runs::Passage> passages;
  std::vector<runs::Passage> firsts;  // the first change for good, for the relaxation time
  std::map<std::string, int> last;
  std::array<double, observers::kRodStates> time_in{};
  double total = 0;
  for (const auto& r : records) {
    if (!r.state_recorded) continue;
    const auto& st = r.state;
    ++sp.replicas;
    if (start == "homogeneous") {
      passages.push_back({st.clustering, st.clustered});
    } else if (!st.clustered) {
      // Never one commuter for good: escaped at its first change for good to another state, or,
      // where there was none (a run shorter than kPersist), censored at the run's end.
      const auto other = std::find_if(st.passages.begin(), st.passages.end(),
                                      [](const auto& q) { return !q.one_commuter; });
      passages.push_back(other != st.passages.end() ? runs::Passage{other->start, true}
                                                    : runs::Passage{st.time, false});
    } else {
      passages.push_back({st.escape, st.escaped});
    }
    firsts.push_back(st.passages.empty() ? runs::Passage{st.time, false}
                                         : runs::Passage{st.passages.front().start, true});
    ++last[observers::rod_state_name(st.last)];
    for (int k = 0; k < observers::kRodStates; ++k) time_in[k] += st.time_in[k];
    total += st.time;
  }
  sp.passage = runs::median_passage(passages);
  const runs::MedianPassage first = runs::median_passage(firsts);
  // Where fewer than half the replicas ever settled, the relaxation is at least their runs.
  sp.relaxation_t0 = (first.known ? first.median : first.lower_bound) + C::kPersist;
  int most = -1;
  for (const auto& [name, n] : last)
    if (n > most) most = n, sp.last_state = name;
  for (int k = 0; k < observers::kRodStates; ++k)
    sp.time_fraction[observers::rod_state_name(static_cast<observers::RodState>(k))] =
        total > 0 ? time_in[k] / total : kNaN;
  return sp;
}

namespace {
std::string state_words(const std::string& rod_state) {
  std::string w = rod_state;
  std::replace(w.begin(), w.end(), '_', ' ');
  return w == "gas beside cluster" ? "gas beside a cluster" : w;
}
std::string t0_text(double t) {
  char b[40];
  std::snprintf(b, sizeof b, "%.3g t0", t);
  return b;
}
}  // namespace

PointVerdict point_verdict(const StartPassage& h, const StartPassage& p) {
  PointVerdict v;
  if (h.collapsed || p.collapsed) {
    v.verdict = v.state = "collapse";
    v.why = std::string(h.collapsed ? "the homogeneous start" : "") +
            (h.collapsed && p.collapsed ? " and " : "") + (p.collapsed ? "the packed start" : "") +
            " stopped by inelastic collapse";
    return v;
  }
  const bool hc = h.changed(), pc = p.changed();
  // The start that persists must have been watched at least as long as the other took to change.
  if (hc != pc) {
    const StartPassage& moved = hc ? h : p;
    const StartPassage& stayed = hc ? p : h;
    if (stayed.persistence() < moved.passage.median) {
      v.verdict = v.state = "undetermined";
      v.why = std::string(hc ? "homogeneous start clustered, median tau_c "
                             : "packed start escaped, median tau_m ") +
              t0_text(moved.passage.median) + ", but the " + (hc ? "packed" : "homogeneous") +
              " start was watched only " + t0_text(stayed.persistence());
      return v;
    }
  }
  if (hc && !pc) {
    v.verdict = "one steady state";
    v.state = "one commuter";
    v.why = "homogeneous start clustered, median tau_c " + t0_text(h.passage.median) +
            "; packed start persists beyond " + t0_text(p.persistence());
  } else if (!hc && pc) {
    v.verdict = "one steady state";
    v.state = state_words(h.last_state.empty() ? "dense_fluid" : h.last_state);
    if (v.state == "one commuter") v.state = "undetermined";  // cannot be: not clustered for good
    v.why = "packed start escaped, median tau_m " + t0_text(p.passage.median) +
            "; homogeneous start persists outside one commuter beyond " + t0_text(h.persistence());
    if (v.state == "undetermined") v.verdict = "undetermined";
  } else if (!hc && !pc) {
    const bool long_h = h.persistence() >= kCoexist * p.relaxation_t0;
    const bool long_p = p.persistence() >= kCoexist * h.relaxation_t0;
    v.verdict = v.state = long_h && long_p ? "coexisting states" : "undetermined";
    if (v.state == "coexisting states") v.state = "coexisting";
    v.why = "homogeneous start persists outside one commuter beyond " + t0_text(h.persistence()) +
            " (" + (long_h ? "at least " : "less than ") + number_text(kCoexist) +
            " times the packed start's relaxation, " + t0_text(p.relaxation_t0) +
            "); packed start persists beyond " + t0_text(p.persistence()) + " (" +
            (long_p ? "at least " : "less than ") + number_text(kCoexist) +
            " times the homogeneous start's, " + t0_text(h.relaxation_t0) + ")";
  } else {
    v.verdict = v.state = "undetermined";
    v.why = "both starts left their state (the states alternate): median tau_c " +
            t0_text(h.passage.median) + ", median tau_m " + t0_text(p.passage.median);
  }
  return v;
}

ClusteringFit fit_clustering_rate(const std::vector<std::pair<double, double>>& ne_tau) {
  std::vector<std::pair<double, double>> use;
  for (const auto& [ne, tau] : ne_tau)
    if (std::isfinite(tau) && tau >= observers::ClusterState::kWindow && ne > 0)
      use.push_back({ne, tau});
  std::sort(use.begin(), use.end());
  if (use.size() > static_cast<std::size_t>(kFitPoints)) use.resize(kFitPoints);
  ClusteringFit f;
  f.points = static_cast<int>(use.size());
  if (use.size() < 2) return f;
  // For a given x_c, log a is the mean of -log tau - log(x - x_c); the residual is the scatter
  // about it. x_c = x_min (1 - 10^-u), u in [0, 9] on a grid, then refined by golden section.
  const double xmin = use.front().first;
  auto fit_at = [&](double xc, double* log_a) {
    double mean = 0;
    for (const auto& [x, tau] : use) mean += -std::log(tau) - std::log(x - xc);
    mean /= static_cast<double>(use.size());
    double r = 0;
    for (const auto& [x, tau] : use) {
      const double d = -std::log(tau) - std::log(x - xc) - mean;
      r += d * d;
    }
    if (log_a) *log_a = mean;
    return r;
  };
  auto xc_of = [&](double u) { return xmin * (1 - std::pow(10.0, -u)); };
  constexpr int kGrid = 4500;
  double best_u = 0, best = fit_at(0, nullptr);
  for (int i = 1; i <= kGrid; ++i) {
    const double u = 9.0 * i / kGrid, r = fit_at(xc_of(u), nullptr);
    if (r < best) best = r, best_u = u;
  }
  double lo = std::max(0.0, best_u - 9.0 / kGrid), hi = std::min(9.0, best_u + 9.0 / kGrid);
  const double g = (std::sqrt(5.0) - 1) / 2;
  for (int it = 0; it < 100; ++it) {
    const double u1 = hi - g * (hi - lo), u2 = lo + g * (hi - lo);
    if (fit_at(xc_of(u1), nullptr) < fit_at(xc_of(u2), nullptr))
      hi = u2;
    else
      lo = u1;
  }
  double log_a = 0;
  f.x_c = xc_of((lo + hi) / 2);
  fit_at(f.x_c, &log_a);
  f.a = std::exp(log_a);
  return f;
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
    // epsilon_crit along N by decided points only (point_verdict): below it the homogeneous
    // start does not cluster (one steady state outside one commuter, or coexisting states),
    // above it it does (one steady state, one commuter). The bracket is the largest decided
    // N epsilon without clustering below the smallest decided one with it; undetermined points
    // and collapse do not count. The fit (fit_clustering_rate) over the clustered points.
    auto clustered = [](const nlohmann::json* p) {
      return p->value("verdict", "") == "one steady state" &&
             p->value("state", "") == "one commuter";
    };
    auto not_clustered = [](const nlohmann::json* p) {
      const std::string v = p->value("verdict", "");
      return v == "coexisting states" ||
             (v == "one steady state" && p->value("state", "") != "one commuter");
    };
    b["epsilon_crit"] = nullptr;
    std::size_t first = row.size();
    for (std::size_t i = 0; i < row.size(); ++i)
      if (clustered(row[i])) {
        first = i;
        break;
      }
    nlohmann::json ec = nlohmann::json::object();
    if (first < row.size()) {
      ec["N_epsilon_clustered"] = ne(row[first]);
      ec["epsilon_clustered"] = ne(row[first]) / N;
      for (std::size_t i = first; i-- > 0;)
        if (not_clustered(row[i])) {
          ec["N_epsilon_not_clustered"] = ne(row[i]);
          ec["epsilon_not_clustered"] = ne(row[i]) / N;
          ec["not_clustered_verdict"] = (*row[i])["verdict"];
          break;
        }
    } else {
      for (std::size_t i = row.size(); i-- > 0;)
        if (not_clustered(row[i])) {
          ec["N_epsilon_not_clustered"] = ne(row[i]);
          ec["epsilon_not_clustered"] = ne(row[i]) / N;
          ec["not_clustered_verdict"] = (*row[i])["verdict"];
          break;
        }
    }
    std::vector<std::pair<double, double>> taus;
    for (const auto* p : row)
      if (clustered(p)) {
        const double tau = number_at(*p, "/starts/homogeneous/passage/median_t0");
        taus.push_back({ne(p), tau});
        ec["tau_c"].push_back({{"N_epsilon", ne(p)}, {"median_t0", number_or_null(tau)}});
      }
    const ClusteringFit fit = fit_clustering_rate(taus);
    ec["fit"] = {{"form", "1/tau_c = a (N epsilon - x_c)"},
                 {"points", fit.points},
                 {"a", number_or_null(fit.a)},
                 {"x_c", number_or_null(fit.x_c)},
                 {"epsilon_crit", number_or_null(fit.x_c / static_cast<double>(N))}};
    if (!ec.empty()) b["epsilon_crit"] = ec;
    b["coexisting"] = nlohmann::json::array();
    b["undetermined"] = nlohmann::json::array();
    for (const auto* p : row) {
      if (p->value("verdict", "") == "coexisting states") b["coexisting"].push_back(ne(p));
      if (p->value("verdict", "") == "undetermined") b["undetermined"].push_back(ne(p));
    }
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
      {"verdict",
       "by first-passage times from both starts (analysis/limits_map.h, point_verdict): one "
       "steady state (the homogeneous start clusters for good and the packed one persists, or "
       "the packed start escapes and the homogeneous one persists outside one commuter), "
       "coexisting states (both persist, each at least " +
           number_text(kCoexist) +
           " times the other's relaxation time), collapse, or undetermined (both lower bounds)"},
      {"epsilon_crit",
       "bracketed by decided points only: the largest N epsilon whose homogeneous start does not "
       "cluster below the smallest where it does; fit 1/tau_c = a (N epsilon - x_c) over the "
       "lowest " +
           std::to_string(kFitPoints) + " clustered points with tau_c >= " +
           number_text(observers::ClusterState::kWindow) + " t0"},
      {"state",
       "fluidized: the dilute window's density exceeds one rod over the free length, 1/(L/d - "
       "N), by more than 2 slack (N - 1) rods (slack = " +
           number_text(observers::ClusterState::kSlack) +
           " of x1, the one-commuter state's slack read from the configuration: rods spread "
           "over the free length that put the cluster's mean distance from its packed places "
           "beyond it); else one commuter if the time fraction with k = 1 is at least " +
           number_text(kOneCommuterShare) + "; else several commuters"},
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
      for (auto& [k, st] : q["starts"].items())
        if (!st.contains("failed")) judge_start(st, p.N);
      decide_point(q);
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
    if (!p.release.empty()) pj["release_scene"] = p.release;
    std::vector<nlohmann::json> made;
    for (const auto& st : s.starts) {
      StartPassage sp;
      pj["starts"][st] =
          start_json(runs + "/" + p.name + "-" + st, st, st == "cluster" && !p.release.empty(), sp);
      if (!pj["starts"][st].contains("failed")) made.push_back(pj["starts"][st]);
    }
    decide_point(pj);
    if (made.empty()) {
      map["points"].push_back(pj);
      continue;
    }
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
    int failed_starts = 0;
    for (const auto& [k, st] : p["starts"].items()) failed_starts += st.contains("failed");
    t.one_start += failed_starts == 1;
    t.one_commuter += s == "one commuter";
    t.several += s == "gas beside a cluster";
    t.fluidized += s == "dense fluid" || s == "dilute fluid";
    t.coexisting += s == "coexisting";
    t.undetermined += s == "undetermined";
    t.undecided += s == "coexisting" || s == "undetermined";
    t.collapse += s == "collapse";
    t.from_release += p.value("source", "") == "release";
    t.agree += p.value("agree", false);
    for (const auto& [k, st] : p["starts"].items()) {
      if (st.contains("cpu_seconds_with_pilot_and_relaxation"))
        t.cpu_seconds += st["cpu_seconds_with_pilot_and_relaxation"].get<double>();
      t.by_target += st.value("stopped_by", "") == "clustered";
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
