#include "runs/result_json.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include "common/checkpoint_file.h"
#include "common/error.h"
#include "common/json_file.h"
#include "common/output.h"
#include "observers/exact_profile.h"
#include "observers/gas_count.h"
#include "runs/first_passage.h"
#include "runs/gas_statistics.h"
#include "runs/observables.h"

namespace knudsen::runs {

// --- the writer ---------------------------------------------------------------------------
namespace {

nlohmann::json configurations_to_json(const std::vector<Configuration>& cs, double time_unit) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& c : cs) a.push_back({{"t", c.t / time_unit}, {"x", c.x}, {"v", c.v}});
  return a;
}

std::uint64_t fingerprint_from_hex(const nlohmann::json& j, const std::string& source) {
  const std::string s = j.get<std::string>();
  std::size_t used = 0;
  std::uint64_t v = 0;
  try {
    v = std::stoull(s, &used, 16);
  } catch (const std::exception&) {
    used = 0;
  }
  if (s.size() != 16 || used != s.size())
    throw UsageError(source + ": a fingerprint must be 16 hex digits (got '" + s + "')");
  return v;
}

std::vector<double> scaled(std::vector<double> v, double f) {
  for (double& x : v) x *= f;
  return v;
}

// Expansions as columns; an expansion still open at the end has duration null.
nlohmann::json expansions_to_json(const std::vector<observers::Expansion>& xs) {
  std::vector<double> start, duration, depth, area, speed, when;
  for (const auto& x : xs) {
    start.push_back(x.start);
    duration.push_back(x.duration);
    depth.push_back(x.depth);
    area.push_back(x.area);
    speed.push_back(x.trigger_speed);
    when.push_back(x.trigger_time);
  }
  return {{"start", start},         {"duration", numbers_or_null(duration)},
          {"depth", depth},         {"area", area},
          {"trigger_speed", speed}, {"trigger_time", when}};
}

std::vector<observers::Expansion> expansions_from_json(const nlohmann::json& j,
                                                       const std::string& source) {
  const auto start = j.at("start").get<std::vector<double>>();
  const auto duration = numbers_or_nan(j.at("duration"));
  const auto depth = j.at("depth").get<std::vector<double>>();
  const auto area = j.at("area").get<std::vector<double>>();
  const auto speed = j.at("trigger_speed").get<std::vector<double>>();
  const auto when = j.at("trigger_time").get<std::vector<double>>();
  for (const auto* v : {&duration, &depth, &area, &speed, &when})
    if (v->size() != start.size())
      throw UsageError(source + ": the expansion columns have different lengths");
  std::vector<observers::Expansion> xs;
  for (std::size_t i = 0; i < start.size(); ++i)
    xs.push_back({start[i], duration[i], depth[i], area[i], speed[i], when[i]});
  return xs;
}

nlohmann::json digest_to_json(const observers::ExpansionDigest& g) {
  std::vector<double> marks(std::begin(observers::kDepthMarks), std::end(observers::kDepthMarks));
  nlohmann::json listed = expansions_to_json(g.listed);
  listed["waiting"] = numbers_or_null(g.listed_waiting);
  std::vector<double> start, end, deepest;
  std::vector<int> count, into_window;
  for (const auto& e : g.deep_episodes) {
    start.push_back(e.start);
    end.push_back(e.end);
    deepest.push_back(e.deepest);
    count.push_back(e.expansions);
    into_window.push_back(e.into_window);
  }
  return {{"count", g.count},
          {"open", g.open},
          {"deeper", {{"depth", marks}, {"count", g.deeper}}},
          {"stride", g.stride},
          {"listed", listed},
          {"deep_episodes",
           {{"start", start},
            {"end", end},
            {"expansions", count},
            {"deepest", deepest},
            {"into_window", into_window}}},
          {"records", {{"start", g.record_start}, {"depth", g.record_depth}}},
          {"batch_depth", g.batch_depth}};
}

// A replica's expansions: the digest, or (results of builds before digests) the full list,
// digested here as the run would have done.
observers::ExpansionDigest digest_from_json(const nlohmann::json& x, const ReplicaRecord& r,
                                            double t0, const std::string& source) {
  if (x.contains("list"))
    return observers::digest_expansions(
        expansions_from_json(x.at("list"), source), observers::GasCount::kMerge * t0,
        r.batch_length, static_cast<int>(r.series.window_time.size()), r.averaged_time);
  observers::ExpansionDigest g;
  const auto fail = [&](const std::string& what) {
    return UsageError(source + ": replica " + std::to_string(r.index) + ": " + what);
  };
  g.count = x.at("count").get<std::uint64_t>();
  g.open = x.at("open").get<int>();
  g.stride = x.at("stride").get<std::uint64_t>();
  if (x.at("deeper").at("depth").get<std::vector<double>>() !=
      std::vector<double>(std::begin(observers::kDepthMarks), std::end(observers::kDepthMarks)))
    throw fail("the expansion digest has other depth marks than this build's");
  g.deeper = x.at("deeper").at("count").get<std::vector<std::uint64_t>>();
  g.listed = expansions_from_json(x.at("listed"), source);
  g.listed_waiting = numbers_or_nan(x.at("listed").at("waiting"));
  if (g.listed_waiting.size() != g.listed.size())
    throw fail("the listed expansions' columns have different lengths");
  const auto& e = x.at("deep_episodes");
  const auto start = e.at("start").get<std::vector<double>>();
  const auto end = e.at("end").get<std::vector<double>>();
  const auto deepest = e.at("deepest").get<std::vector<double>>();
  const auto count = e.at("expansions").get<std::vector<int>>();
  const auto into_window = e.at("into_window").get<std::vector<int>>();
  if (end.size() != start.size() || deepest.size() != start.size() ||
      count.size() != start.size() || into_window.size() != start.size())
    throw fail("the deep episodes' columns have different lengths");
  for (std::size_t i = 0; i < start.size(); ++i)
    g.deep_episodes.push_back({start[i], end[i], count[i], into_window[i], deepest[i]});
  g.record_start = x.at("records").at("start").get<std::vector<double>>();
  g.record_depth = x.at("records").at("depth").get<std::vector<double>>();
  if (g.record_depth.size() != g.record_start.size())
    throw fail("the expansion records' columns have different lengths");
  g.batch_depth = x.at("batch_depth").get<std::vector<double>>();
  if (g.batch_depth.size() != r.series.window_time.size())
    throw fail("batch_depth has " + std::to_string(g.batch_depth.size()) + " batches, the series " +
               std::to_string(r.series.window_time.size()));
  return g;
}

// A replica's gas count; episodes as columns, an open one with duration null.
nlohmann::json gas_to_json(const observers::GasRecord& g) {
  std::vector<double> start, duration;
  std::vector<int> k_max;
  nlohmann::json time_at_k = nlohmann::json::array();
  for (const auto& e : g.episodes) {
    start.push_back(e.start);
    duration.push_back(e.duration);
    k_max.push_back(e.k_max);
    time_at_k.push_back(e.time_at_k);
  }
  return {{"time_t0", g.time},
          {"time_at_k_t0", g.time_at_k},
          {"episodes_dropped", g.episodes_dropped},
          {"episodes",
           {{"start_t0", start},
            {"duration_t0", numbers_or_null(duration)},
            {"k_max", k_max},
            {"time_at_k_t0", time_at_k}}}};
}

observers::GasRecord gas_from_json(const nlohmann::json& j, const std::string& source) {
  observers::GasRecord g;
  g.time = j.at("time_t0").get<double>();
  g.time_at_k = j.at("time_at_k_t0").get<std::vector<double>>();
  g.episodes_dropped = j.at("episodes_dropped").get<std::uint64_t>();
  const auto& e = j.at("episodes");
  const auto start = e.at("start_t0").get<std::vector<double>>();
  const auto duration = numbers_or_nan(e.at("duration_t0"));
  const auto k_max = e.at("k_max").get<std::vector<int>>();
  const auto& times = e.at("time_at_k_t0");
  if (g.time_at_k.size() != observers::GasCount::kMaxK + 1)
    throw UsageError(source + ": gas time_at_k_t0 must have " +
                     std::to_string(observers::GasCount::kMaxK + 1) + " entries");
  if (duration.size() != start.size() || k_max.size() != start.size() ||
      times.size() != start.size())
    throw UsageError(source + ": the gas episode columns have different lengths");
  for (std::size_t i = 0; i < start.size(); ++i)
    g.episodes.push_back({start[i], duration[i], k_max[i], times.at(i).get<std::vector<double>>()});
  return g;
}

// A replica's state record (observers/cluster_state.h), times in t0; a clustering or escape time
// that was not seen is null, with the time it is known to exceed.
nlohmann::json state_to_json(const observers::StateRecord& r) {
  nlohmann::json time_in;
  for (int s = 0; s < observers::kRodStates; ++s)
    time_in[observers::rod_state_name(static_cast<observers::RodState>(s))] = r.time_in[s];
  std::vector<double> start;
  std::vector<int> one;
  for (const auto& p : r.passages) {
    start.push_back(p.start);
    one.push_back(p.one_commuter ? 1 : 0);
  }
  auto passage = [](bool seen, double t) {
    return nlohmann::json{{"seen", seen},
                          {"t0", seen ? nlohmann::json(t) : nlohmann::json(nullptr)},
                          {"exceeds_t0", seen ? nlohmann::json(nullptr) : nlohmann::json(t)}};
  };
  nlohmann::json j = {{"time_t0", r.time},
                      {"time_in_state_t0", time_in},
                      {"passages", {{"start_t0", start}, {"one_commuter", one}}},
                      {"passages_dropped", r.passages_dropped},
                      {"clustering", passage(r.clustered, r.clustering)},
                      {"last_state", observers::rod_state_name(r.last)},
                      {"last_delta_over_x1", r.last_delta}};
  if (r.clustered) j["escape"] = passage(r.escaped, r.escape);
  return j;
}

observers::StateRecord state_from_json(const nlohmann::json& j, const std::string& source) {
  observers::StateRecord r;
  r.time = j.at("time_t0").get<double>();
  const auto& t = j.at("time_in_state_t0");
  for (int s = 0; s < observers::kRodStates; ++s)
    r.time_in[s] =
        t.at(observers::rod_state_name(static_cast<observers::RodState>(s))).get<double>();
  const auto start = j.at("passages").at("start_t0").get<std::vector<double>>();
  const auto one = j.at("passages").at("one_commuter").get<std::vector<int>>();
  if (one.size() != start.size())
    throw UsageError(source + ": the state passages' columns have different lengths");
  for (std::size_t i = 0; i < start.size(); ++i) r.passages.push_back({start[i], one[i] != 0});
  r.passages_dropped = j.at("passages_dropped").get<std::uint64_t>();
  auto passage = [&](const nlohmann::json& p, bool& seen, double& t) {
    seen = p.at("seen").get<bool>();
    t = (seen ? p.at("t0") : p.at("exceeds_t0")).get<double>();
  };
  passage(j.at("clustering"), r.clustered, r.clustering);
  if (r.clustered) passage(j.at("escape"), r.escaped, r.escape);
  const std::string last = j.at("last_state").get<std::string>();
  for (int s = 0; s < observers::kRodStates; ++s)
    if (last == observers::rod_state_name(static_cast<observers::RodState>(s)))
      r.last = static_cast<observers::RodState>(s);
  r.last_delta = j.at("last_delta_over_x1").get<double>();
  return r;
}

nlohmann::json median_json(const MedianPassage& m) {
  const auto inf = [](double x) {
    return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
  };
  nlohmann::json j = {{"replicas", m.replicas}, {"seen", m.seen}, {"known", m.known}};
  if (m.known) {
    j["median_t0"] = m.median;
    j["interval_95_t0"] = {m.lower, inf(m.upper)};
  } else {
    j["median_exceeds_t0"] = m.lower_bound;
  }
  return j;
}

// The states of all replicas together: time fractions and the first-passage medians.
nlohmann::json state_summary(const std::vector<ReplicaRecord>& records, const engine::System& sys) {
  using C = observers::ClusterState;
  std::array<double, observers::kRodStates> time_in{};
  double total = 0;
  std::vector<Passage> clustering, escape;
  for (const auto& r : records) {
    if (!r.state_recorded) continue;
    for (int s = 0; s < observers::kRodStates; ++s) time_in[s] += r.state.time_in[s];
    total += r.state.time;
    clustering.push_back({r.state.clustering, r.state.clustered});
    if (r.state.clustered) escape.push_back({r.state.escape - r.state.clustering, r.state.escaped});
  }
  nlohmann::json fraction;
  for (int s = 0; s < observers::kRodStates; ++s)
    fraction[observers::rod_state_name(static_cast<observers::RodState>(s))] =
        total > 0 ? nlohmann::json(time_in[s] / total) : nlohmann::json(nullptr);
  return {{"definition",
           "gas rods 0..k-1 by the gas count (meta.gas); delta, the mean distance of rods k..N-1 "
           "from their packed places at the right wall, is within slack_fraction x1 (packed) or "
           "not; one_commuter: packed, k = 1; gas_beside_cluster: packed, k >= 2; otherwise "
           "dilute_fluid when k > N/2, dense_fluid else. Windows of window_t0 are one commuter "
           "when at least half their samples are; a change for good: persist_t0 of windows in a "
           "row of one commuter, or of other, dated by its first window's start. Clustering time: "
           "the first change to one commuter; escape time: the first "
           "change away from it after clustering, counted from the clustering time"},
          {"slack_fraction", C::kSlack},
          {"x1", sys.L - (sys.N - 1) * sys.d},
          {"window_t0", C::kWindow},
          {"persist_t0", C::kPersist},
          {"sample_t0", observers::GasCount::kSample},
          {"replicas", clustering.size()},
          {"time_fraction", fraction},
          {"clustering", median_json(median_passage(clustering))},
          {"escape", median_json(median_passage(escape))},
          {"median_method",
           "Kaplan-Meier over the replicas, censored where the passage was not seen; the "
           "median's 95% interval by Brookmeyer-Crowley with Greenwood's variance; where the "
           "survival stays above one half the median is only bounded from below"}};
}

// The gas counts of all replicas together (each replica's own are in its record).
nlohmann::json gas_summary(const std::vector<ReplicaRecord>& records, const engine::System& sys) {
  using G = observers::GasCount;
  const GasStatistics s = gas_statistics(records);
  const double coverage = episode_coverage(records, sys.t0(), kAllBatches);
  std::vector<int> k;
  for (int i = 1; i <= G::kMaxK + 1; ++i) k.push_back(i);
  return {{"definition",
           "rods 0..k-1 are in the gas (rod 0 the commuter): k - 1 is the largest rod i >= 1 "
           "whose free gap to rod i + 1 (rod N - 1: to the right wall) exceeded gap_fraction x1, "
           "x1 = L - (N - 1) d, at some sample within the last hold_t0, else k = 1; sampled every "
           "sample_t0, each sample standing for the interval before it; the last bin of k holds "
           "every k > max_k; an episode, one independent event, runs from the sample where k "
           "first reaches 2 to the end of its last interval at k >= 2 before k stays 1 for "
           "longer than merge_t0 (only the first max_episodes_per_replica of a replica are "
           "listed, in its record)"},
          {"gap_fraction", G::kGapFraction},
          {"x1", sys.L - (sys.N - 1) * sys.d},
          {"sample_t0", G::kSample},
          {"hold_t0", G::kHold},
          {"merge_t0", G::kMerge},
          {"max_k", G::kMaxK},
          {"max_episodes_per_replica", G::kMaxEpisodes},
          {"replicas", s.replicas},
          {"averaged_time_t0", s.time},
          {"k", k},
          {"time_at_k_t0", s.time_at_k},
          {"time_fraction", numbers_or_null(s.fraction)},
          {"episodes",
           {{"count", s.episodes.size() + s.episodes_dropped},
            {"listed", s.episodes.size()},
            {"dropped", s.episodes_dropped},
            {"open_at_end", s.open},
            {"longest_closed_t0", s.longest},
            {"replica", s.replica_index},
            {"per_replica", s.episodes_per_replica},
            {"coverage", coverage},
            {"effective", effective_episodes(records, sys.t0(), kAllBatches)},
            {"rare", coverage < kRareCoverage},
            {"rare_definition",
             "the episodes count as independent rare events (the rule of ten in "
             "meta.observables) only while they cover less than " +
                 std::to_string(kRareCoverage).substr(0, 3) +
                 " of the averaging time; otherwise more rods than the commuter are the gas's "
                 "normal state, and the blocking error carries them"}}}};
}

nlohmann::json observables_json(const std::vector<ReplicaRecord>& records,
                                const engine::System& sys, double bin, const KnownGasRate* known) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& name : summary_names())
    j[name] =
        summary_json(observable_summary(records, sys, bin, name, kAllBatches, known), sys.t0());
  return j;
}

// The expansion statistics of all replicas together (each replica's own are in its record).
nlohmann::json expansions_summary(const std::vector<ReplicaRecord>& records,
                                  const engine::System& sys) {
  using X = observers::ExpansionRecorder;
  std::vector<double> depth_lo, speed_lo;
  for (int k = 0; k < X::kDepthBins; ++k) depth_lo.push_back(X::depth_bin_lo(k));
  for (int k = 0; k < X::kSpeedBins; ++k) speed_lo.push_back(X::speed_bin_lo(k));
  std::vector<double> depth_time(X::kDepthBins), launches(X::kSpeedBins), arrivals(X::kSpeedBins),
      arrival_sum(X::kSpeedBins), arrival_max(X::kSpeedBins);
  std::size_t count = 0;
  double time = 0;
  for (const auto& r : records) {
    if (r.depth_time.size() != depth_time.size() || r.launches.size() != launches.size()) continue;
    for (int k = 0; k < X::kDepthBins; ++k) depth_time[k] += r.depth_time[k];
    for (int k = 0; k < X::kSpeedBins; ++k) {
      launches[k] += r.launches[k];
      arrivals[k] += r.arrivals[k];
      arrival_sum[k] += r.arrival_sum[k];
      arrival_max[k] = std::max(arrival_max[k], r.arrival_max[k]);
    }
    count += r.expansions.count;
    time += r.averaged_time;
  }
  const DeepExpansions deep = deep_expansions(records, sys.t0());
  return {{"definition",
           "depth D: the cluster's left edge left of x1 = L - (N - 1) d, as a fraction of x1; an "
           "expansion starts when D exceeds the threshold and ends when D falls below half of "
           "it; its trigger is the commuter's last launch before it"},
          {"threshold", X::kThreshold},
          {"x1", sys.L - (sys.N - 1) * sys.d},
          {"averaged_time_t0", time / sys.t0()},
          {"count", count},
          {"depth_bin_lo", depth_lo},
          {"depth_time_t0", scaled(depth_time, 1 / sys.t0())},
          {"speed_bin_lo", speed_lo},
          {"launches", launches},
          {"arrivals", arrivals},
          {"arrival_depth_sum", arrival_sum},
          {"arrival_depth_max", arrival_max},
          {"deep",
           {{"depth", observers::kDeepDepth},
            {"count", deep.deep},
            {"independent_episodes", deep.deep_episodes},
            {"merge_t0", observers::GasCount::kMerge},
            {"into_window", deep.into_window},
            {"deepest", deep.deepest},
            {"time_fraction", deep.time_fraction},
            {"needed_time_t0", deep.needed_time / sys.t0()}}}};
}

}  // namespace

nlohmann::json summary_json(const Summary& s, double t0) {
  nlohmann::json j = {{"value", number_or_null(s.value)},
                      {"error", number_or_null(s.error)},
                      {"error_blocking", number_or_null(s.error_blocking)},
                      {"error_replicas", number_or_null(s.error_replicas)},
                      {"converged", s.converged},
                      {"replicas", s.replicas},
                      {"variance_ratio", number_or_null(s.F)},
                      {"variance_ratio_accepted", {number_or_null(s.F_lo), number_or_null(s.F_hi)}},
                      {"drift_first_tenth_to_second_half", number_or_null(s.drift)},
                      {"concentration",
                       {{"G", number_or_null(s.G)},
                        {"limit", number_or_null(s.G_limit)},
                        {"furthest_replica", s.furthest}}},
                      {"needed_time_t0", number_or_null(s.needed_time / t0)},
                      {"time_for_1pct_t0", number_or_null(s.time_for_1pct / t0)}};
  if (!s.converged) j["not_converged_because"] = s.reason();
  return j;
}

nlohmann::json record_to_json(const ReplicaRecord& r) {
  std::vector<double> t0, t1, t2, ex;
  for (const auto& s : r.totals) {
    t0.push_back(s.time);
    t1.push_back(s.vel);
    t2.push_back(s.vel2);
    ex.push_back(s.exchange);
  }
  nlohmann::json j = {{"index", r.index},
                      {"seed", r.seed},
                      {"averaged_time", r.averaged_time},
                      {"simulated_time", r.simulated_time},
                      {"cpu_seconds", r.cpu_seconds},
                      {"cpu_seconds_transient", r.cpu_seconds_transient},
                      {"collisions", r.collisions},
                      {"hot_wall_hits", r.hot_wall_hits},
                      {"collisions_total", r.collisions_total},
                      {"elastic_by_tc", r.elastic_by_tc},
                      {"energy",
                       {{"injected", r.energy_injected},
                        {"dissipated", r.energy_dissipated},
                        {"kinetic_now", r.kinetic_energy}}},
                      {"batches", r.batches},
                      {"batch_length", r.batch_length},
                      {"sums", {{"time", t0}, {"vel", t1}, {"vel2", t2}, {"exchange", ex}}},
                      {"errors",
                       {{"n", r.n_err},
                        {"u", numbers_or_null(r.u_err)},
                        {"T", numbers_or_null(r.T_err)},
                        {"E_exch", r.E_err}}},
                      {"plateau_reached",
                       {{"bins_visited", r.bins_visited},
                        {"n", r.n_converged},
                        {"T", r.T_converged},
                        {"E_exch", r.E_converged}}},
                      {"trace", {{"t", r.trace_t}, {"x_cm", r.trace_x_cm}}},
                      {"snapshots", configurations_to_json(r.configurations, 1.0)},
                      {"series",
                       {{"window_time", r.series.window_time},
                        {"window_vel", r.series.window_vel},
                        {"window_vel2", r.series.window_vel2},
                        {"spread", r.series.spread},
                        {"exch_peak", r.series.exch_peak},
                        {"x_cm", r.series.x_cm}}},
                      {"expansions",
                       {{"depth_time", r.depth_time},
                        {"launches", r.launches},
                        {"arrivals", r.arrivals},
                        {"arrival_depth_sum", r.arrival_sum},
                        {"arrival_depth_max", r.arrival_max},
                        {"digest", digest_to_json(r.expansions)}}}};
  if (r.fingerprint_transient != 0)
    j["fingerprint"] = {{"transient_end", hex64(r.fingerprint_transient)},
                        {"end", hex64(r.fingerprint_end)}};
  if (!r.gas.time_at_k.empty()) j["gas"] = gas_to_json(r.gas);  // absent when merged from old
  if (r.state_recorded) j["state"] = state_to_json(r.state);
  return j;
}

ReplicaRecord record_from_json(const nlohmann::json& j, const std::string& source,
                               double time_unit) {
  try {
    ReplicaRecord r;
    r.index = j.at("index").get<int>();
    r.seed = j.at("seed").get<std::uint64_t>();
    r.averaged_time = j.at("averaged_time").get<double>();
    r.simulated_time = j.at("simulated_time").get<double>();
    r.cpu_seconds = j.at("cpu_seconds").get<double>();
    r.cpu_seconds_transient = j.value("cpu_seconds_transient", 0.0);
    if (j.contains("fingerprint")) {
      r.fingerprint_transient =
          fingerprint_from_hex(j.at("fingerprint").at("transient_end"), source);
      r.fingerprint_end = fingerprint_from_hex(j.at("fingerprint").at("end"), source);
    }
    r.collisions = j.at("collisions").get<std::uint64_t>();
    r.hot_wall_hits = j.at("hot_wall_hits").get<std::uint64_t>();
    r.collisions_total = j.at("collisions_total").get<std::uint64_t>();
    r.elastic_by_tc = j.at("elastic_by_tc").get<std::uint64_t>();
    r.energy_injected = j.at("energy").at("injected").get<double>();
    r.energy_dissipated = j.at("energy").at("dissipated").get<double>();
    r.kinetic_energy = j.at("energy").at("kinetic_now").get<double>();
    r.batches = j.at("batches").get<int>();
    r.batch_length = j.at("batch_length").get<double>();
    const auto& s = j.at("sums");
    const auto t0 = s.at("time").get<std::vector<double>>(),
               t1 = s.at("vel").get<std::vector<double>>(),
               t2 = s.at("vel2").get<std::vector<double>>(),
               ex = s.at("exchange").get<std::vector<double>>();
    if (t1.size() != t0.size() || t2.size() != t0.size() || ex.size() != t0.size())
      throw UsageError(source + ": replica " + std::to_string(r.index) +
                       " has sums of different lengths");
    for (std::size_t k = 0; k < t0.size(); ++k) r.totals.push_back({t0[k], t1[k], t2[k], ex[k]});
    const auto& e = j.at("errors");
    r.n_err = numbers_or_nan(e.at("n"));
    r.u_err = numbers_or_nan(e.at("u"));
    r.T_err = numbers_or_nan(e.at("T"));
    r.E_err = numbers_or_nan(e.at("E_exch"));
    const auto& p = j.at("plateau_reached");
    r.bins_visited = p.at("bins_visited").get<int>();
    r.n_converged = p.at("n").get<int>();
    r.T_converged = p.at("T").get<int>();
    r.E_converged = p.at("E_exch").get<int>();
    r.trace_t = j.at("trace").at("t").get<std::vector<double>>();
    r.trace_x_cm = j.at("trace").at("x_cm").get<std::vector<double>>();
    if (j.contains("snapshots"))  // absent in results of runs without --snapshot-at
      for (const auto& c : j.at("snapshots"))
        r.configurations.push_back({c.at("t").get<double>(), c.at("x").get<std::vector<double>>(),
                                    c.at("v").get<std::vector<double>>()});
    // Results of builds before the batch series and expansions were recorded lack both: their
    // observables then have replica errors only.
    if (!j.contains("series")) return r;
    const auto& ser = j.at("series");
    r.series.window_time = ser.at("window_time").get<std::vector<double>>();
    r.series.window_vel = ser.at("window_vel").get<std::vector<double>>();
    r.series.window_vel2 = ser.at("window_vel2").get<std::vector<double>>();
    r.series.spread = ser.at("spread").get<std::vector<double>>();
    r.series.exch_peak = ser.at("exch_peak").get<std::vector<double>>();
    r.series.x_cm = ser.at("x_cm").get<std::vector<double>>();
    for (const auto* v : {&r.series.window_vel, &r.series.window_vel2, &r.series.spread,
                          &r.series.exch_peak, &r.series.x_cm})
      if (v->size() != r.series.window_time.size())
        throw UsageError(source + ": replica " + std::to_string(r.index) +
                         " has batch series of different lengths");
    const auto& x = j.at("expansions");
    r.depth_time = x.at("depth_time").get<std::vector<double>>();
    r.launches = x.at("launches").get<std::vector<double>>();
    r.arrivals = x.at("arrivals").get<std::vector<double>>();
    r.arrival_sum = x.at("arrival_depth_sum").get<std::vector<double>>();
    r.arrival_max = x.at("arrival_depth_max").get<std::vector<double>>();
    r.expansions =
        digest_from_json(x.contains("digest") ? x.at("digest") : x, r, time_unit, source);
    // Results of builds before the gas was counted lack it.
    if (j.contains("gas")) r.gas = gas_from_json(j.at("gas"), source);
    r.state_recorded = j.contains("state");
    if (r.state_recorded) r.state = state_from_json(j.at("state"), source);
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw UsageError(source + ": not a knudsen md result (" + e.what() + ")");
  }
}

void write_results(nlohmann::json& j, const std::vector<ReplicaRecord>& records,
                   const engine::System& sys, double bin, const KnownGasRate* known) {
  const BinGeometry g = bin_geometry(observers::ExactProfile(sys.L, bin, 1.0));
  const Combined c = combine(records, g.x, g.width);
  j["profile"] = {{"x", c.x}};
  auto& prof = j["profile"];
  for (const auto& [name, col] : {std::pair{"n", &c.n}, std::pair{"T", &c.T}, std::pair{"u", &c.u},
                                  std::pair{"E_exch", &c.E}}) {
    const std::string k = name;
    prof[k] = numbers_or_null(col->value);
    prof[k + "_err"] = numbers_or_null(col->err);
    prof[k + "_err_blocking"] = numbers_or_null(col->err_blocking);
    prof[k + "_err_replicas"] = numbers_or_null(col->err_replicas);
  }
  const double t0 = sys.t0();
  std::vector<double> trace_t;
  std::vector<double> trace_x;
  for (const auto& r : records)
    if (r.index == 0) {
      for (double t : r.trace_t) trace_t.push_back(t / t0);
      trace_x = r.trace_x_cm;
    }
  j["trace"] = {{"t", trace_t}, {"x_cm", trace_x}};
  // The configurations of every replica, times in t0 from the initial condition.
  j["snapshots"] = nlohmann::json::array();
  for (const auto& r : records)
    for (auto c : configurations_to_json(r.configurations, t0)) {
      c["replica"] = r.index;
      j["snapshots"].push_back(std::move(c));
    }
  j["replicas"] = nlohmann::json::array();
  std::uint64_t collisions = 0, hits = 0, elastic = 0;
  double cpu = 0, cpu_transient = 0;
  for (const auto& r : records) {
    cpu_transient += r.cpu_seconds_transient;
    j["replicas"].push_back(record_to_json(r));
    collisions += r.collisions;
    hits += r.hot_wall_hits;
    elastic += r.elastic_by_tc;
    cpu += r.cpu_seconds;
  }
  auto& m = j["meta"];
  m["t0"] = t0;
  m["epsilon"] = sys.epsilon();
  m["N_epsilon"] = sys.N * sys.epsilon();
  m["replica_count"] = records.size();
  m["collisions"] = collisions;
  m["wall_hits"] = hits;
  m["collisions_made_elastic_by_tc"] = elastic;
  m["cpu_seconds"] = cpu;
  m["cpu_seconds_transient"] = cpu_transient;
  m["collisions_per_cpu_second"] = collisions / std::max(cpu, 1e-9);
  m["averaged_time_t0"] = c.averaged_time / t0;
  m["observables"] = observables_json(records, sys, bin, known);
  m["expansions"] = expansions_summary(records, sys);
  m["gas"] = gas_summary(records, sys);
  m["state"] = state_summary(records, sys);
  // Whether the rate of multi-commuter states is known beyond this run's own episodes.
  m["gas"]["reference"] =
      known ? nlohmann::json{{"source", known->source},
                             {"episodes", known->episodes},
                             {"averaged_time_t0", known->time_t0},
                             {"coverage", known->coverage},
                             {"time_for_10_t0", known->episodes > 0
                                                    ? nlohmann::json(known->needed_t0())
                                                    : nlohmann::json(nullptr)}}
            : nlohmann::json(
                  "none given (md --rare-reference): the rate of multi-commuter states "
                  "is known only from this run's own episodes");
  const bool all = c.n_converged == c.bins_visited && c.T_converged == c.bins_visited;
  m["errors"] = {
      {"method", "batch means of " + std::to_string(observers::ExactProfile::kMaxBatches) +
                     " batches per replica with automatic blocking (Flyvbjerg-Petersen levels, "
                     "Jonsson's test); replicas combined as independent"},
      {"bins_visited", c.bins_visited},
      {"plateau_reached", {{"n", c.n_converged}, {"T", c.T_converged}, {"E_exch", c.E_converged}}},
      {"all_converged", all}};
}

engine::System system_from_params(const nlohmann::json& p, const std::string& source) {
  try {
    return {p.at("N").get<int>(), p.at("L").get<double>(), p.at("d").get<double>(),
            p.at("e").get<double>(), p.at("T0").get<double>()};
  } catch (const nlohmann::json::exception&) {
    throw UsageError(source + ": meta.params lacks one of N, L, d, e, T0");
  }
}

std::string profile_csv(const nlohmann::json& j) {
  // The columns figures read by position come first; the two estimates behind each error after.
  const std::vector<std::string> names = {"x",
                                          "n",
                                          "n_err",
                                          "T",
                                          "T_err",
                                          "u",
                                          "u_err",
                                          "E_exch",
                                          "E_exch_err",
                                          "n_err_blocking",
                                          "n_err_replicas",
                                          "T_err_blocking",
                                          "T_err_replicas"};
  std::vector<std::vector<double>> cols;
  for (const auto& n : names) cols.push_back(numbers_or_nan(j.at("profile").at(n)));
  std::vector<const std::vector<double>*> ptrs;
  for (const auto& c : cols) ptrs.push_back(&c);
  return csv_table(
      {std::string("knudsen ") + j["meta"]["command"].get<std::string>() + " " + version(),
       "params " + j["meta"]["params"].dump()},
      names, ptrs);
}

// --- the reader ---------------------------------------------------------------------------
namespace {

std::vector<double> column(const nlohmann::json& table, const char* name, const std::string& path,
                           const char* where) {
  if (!table.contains(name) || !table.at(name).is_array())
    throw UsageError(path + ": no " + where + " column \"" + name + "\"");
  return numbers_or_nan(table.at(name));
}

void scale(std::vector<double>& v, double factor) {
  for (double& x : v) x *= factor;
}

void read_profiles(MdResult& m, const nlohmann::json& j) {
  const auto& s = m.sys;
  if (!(s.d > 0)) throw UsageError(m.path + ": the paper's units need rods of finite size (d > 0)");
  const auto& p = value_at(j, "/profile", m.path);
  if (!p.is_object()) throw UsageError(m.path + ": \"profile\" is not an object");
  m.x = column(p, "x", m.path, "profile");
  m.n = column(p, "n", m.path, "profile");
  m.n_err = column(p, "n_err", m.path, "profile");
  m.T = column(p, "T", m.path, "profile");
  m.T_err = column(p, "T_err", m.path, "profile");
  m.u = column(p, "u", m.path, "profile");
  m.u_err = column(p, "u_err", m.path, "profile");
  m.E = column(p, "E_exch", m.path, "profile");
  m.E_err = column(p, "E_exch_err", m.path, "profile");
  for (const auto* c : {&m.n, &m.n_err, &m.T, &m.T_err, &m.u, &m.u_err, &m.E, &m.E_err})
    if (c->size() != m.x.size())
      throw UsageError(m.path + ": the profile columns must have one length");
  if (m.x.size() < 2 || !std::is_sorted(m.x.begin(), m.x.end()))
    throw UsageError(m.path + ": profile x must hold at least 2 increasing bin centres");
  const double bin = value_at(m.meta, "/params/bin", m.path).is_number()
                         ? value_at(m.meta, "/params/bin", m.path).get<double>()
                         : NAN;
  if (!(bin > 0)) throw UsageError(m.path + ": meta.params.bin must be a number > 0");
  m.bin = bin / s.d;
  const double tau = s.d / std::sqrt(s.T0);
  scale(m.x, 1 / s.d);
  scale(m.n, s.d);
  scale(m.n_err, s.d);
  scale(m.T, 1 / s.T0);
  scale(m.T_err, 1 / s.T0);
  scale(m.u, 1 / std::sqrt(s.T0));
  scale(m.u_err, 1 / std::sqrt(s.T0));
  scale(m.E, s.d * tau / s.T0);
  scale(m.E_err, s.d * tau / s.T0);
  if (j.contains("trace")) {
    m.trace_t = column(j.at("trace"), "t", m.path, "trace");
    m.trace_x_cm = column(j.at("trace"), "x_cm", m.path, "trace");
    scale(m.trace_x_cm, 1 / s.d);
  }
}

void read_records(MdResult& m, const nlohmann::json& j) {
  if (!j.contains("replicas") || !j.at("replicas").is_array())
    throw UsageError(m.path + ": is not a knudsen md result (no replicas)");
  for (const auto& r : j.at("replicas"))
    m.records.push_back(record_from_json(r, m.path, m.sys.t0()));
}

}  // namespace

MdResult read_md_result(const std::string& path, MdContent content) {
  return md_result_from_json(read_json_file(path, "md result"), path, content);
}

MdResult md_result_from_json(const nlohmann::json& j, const std::string& path, MdContent content) {
  MdResult m;
  m.path = path;
  if (!j.is_object()) throw UsageError(path + ": is not a knudsen md result (not an object)");
  m.meta = value_at(j, "/meta", path);
  m.sys = system_from_params(value_at(m.meta, "/params", path), path);
  try {
    m.sys.validate();
  } catch (const UsageError& e) {
    throw UsageError(path + ": meta.params: " + e.what());
  }
  if (content == MdContent::Profiles)
    read_profiles(m, j);
  else
    read_records(m, j);
  return m;
}

KnownGasRate known_gas_rate(const std::string& path, const engine::System& sys) {
  const MdResult ref = [&] {
    try {
      return read_md_result(path, MdContent::Records);
    } catch (const UsageError& e) {
      throw UsageError(std::string("flag --rare-reference: ") + e.what());
    }
  }();
  const auto same = [](double a, double b) { return std::abs(a - b) <= 1e-12 * std::abs(b); };
  const auto describe = [](const engine::System& s) {
    char b[96];
    std::snprintf(b, sizeof b, "N = %d, e = %.10g, L/d = %.10g", s.N, s.e, s.L / s.d);
    return std::string(b);
  };
  if (ref.sys.N != sys.N || !same(ref.sys.e, sys.e) || !same(ref.sys.L * sys.d, sys.L * ref.sys.d))
    throw UsageError("flag --rare-reference: " + path + " is a run of " + describe(ref.sys) +
                     ", not of this run's " + describe(sys));
  const GasStatistics g = gas_statistics(ref.records);
  if (g.replicas == 0)
    throw UsageError("flag --rare-reference: " + path +
                     " recorded no gas count (a result of an "
                     "older build)");
  KnownGasRate k;
  k.source = path;
  k.episodes = static_cast<double>(g.episodes.size() + g.episodes_dropped);
  k.time_t0 = g.time;
  k.coverage = episode_coverage(ref.records, ref.sys.t0(), kAllBatches);
  return k;
}

}  // namespace knudsen::runs
