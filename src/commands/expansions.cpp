// knudsen expansions: the distributions of an md result's recorded expansions (depth, duration,
// waiting time, as survival functions) and the shares of the window's density and of S that
// the expansions carry (runs/expansion_statistics.h); and those of its multi-commuter episodes
// (runs/gas_statistics.h): lifetimes, gaps, largest k and the time at each k.
#include "observers/expansions.h"

#include <cmath>

#include "common/command.h"
#include "common/error.h"
#include "common/output.h"
#include "common/params.h"
#include "runs/expansion_statistics.h"
#include "runs/gas_statistics.h"
#include "runs/result_json.h"
#include "runs/summaries.h"

namespace knudsen {
namespace {

nlohmann::json survival_json(const runs::Survival& s, double unit) {
  std::vector<double> x = s.x;
  for (double& v : x) v /= unit;
  return {{"x", x}, {"p", s.p}};
}

// P(X >= x) = exp(-x / mean) at the survival function's points: memoryless events of that mean.
std::vector<double> memoryless(const runs::Survival& s, double mean) {
  std::vector<double> p;
  for (double x : s.x) p.push_back(std::exp(-x / mean));
  return p;
}

// The multi-commuter episodes (times in t0 already).
nlohmann::json gas_json(const std::vector<runs::ReplicaRecord>& records, double t0) {
  using G = observers::GasCount;
  const runs::GasStatistics g = runs::gas_statistics(records);
  const runs::GasEpisodeDistributions d = runs::gas_episode_distributions(g);
  const runs::HighFraction h = runs::high_fraction(g);
  nlohmann::json j;
  j["definition"] =
      "the episodes of meta.gas (observers/gas_count.h), listed ones of every recording replica, "
      "times in t0: survival functions P(X >= x) of the closed episodes' durations and of the "
      "gaps from one episode's end to the next one's start in the same replica, each with "
      "exp(-x / mean) (memoryless events of the same mean); the episodes per largest k; the "
      "fraction of the averaged time at each k (last bin: k > max_k) and at k >= 2 with the "
      "replicas' scatter as its error; residual_at_merge: E[D - merge | D >= merge]; carriers: "
      "the fewest episodes (longest time at k >= 2 first) that hold half the time at k >= 2";
  j["replicas"] = g.replicas;
  j["averaged_time_t0"] = g.time;
  j["count"] = g.episodes.size() + g.episodes_dropped;
  j["listed"] = g.episodes.size();
  j["closed"] = d.closed;
  j["merge_t0"] = G::kMerge;
  j["mean_duration_t0"] = number_or_null(d.mean_duration);
  j["cv_duration"] = number_or_null(d.cv);
  j["residual_at_merge_t0"] = number_or_null(d.residual_at_merge);
  j["mean_gap_t0"] = number_or_null(d.mean_gap);
  j["carriers"] = d.carriers;
  j["duration"] = survival_json(d.duration, 1.0);
  j["duration"]["memoryless"] = memoryless(d.duration, d.mean_duration);
  j["gap"] = survival_json(d.gap, 1.0);
  j["gap"]["memoryless"] = memoryless(d.gap, d.mean_gap);
  // P(k_max >= k) over all listed episodes, summed from the top.
  std::vector<double> at_least(d.k_max_count.size());
  double above = 0, listed = 0;
  for (int c : d.k_max_count) listed += c;
  for (std::size_t i = d.k_max_count.size(); i-- > 0;) {
    above += d.k_max_count[i];
    at_least[i] = above / listed;
  }
  j["k_max"] = {{"k", d.k_max_value}, {"episodes", d.k_max_count}, {"at_least", at_least}};
  std::vector<int> k;
  for (int i = 1; i <= G::kMaxK + 1; ++i) k.push_back(i);
  j["time_fraction"] = {{"k", k}, {"fraction", numbers_or_null(g.fraction)}};
  j["high_fraction"] = {{"value", number_or_null(h.value)},
                        {"error", number_or_null(h.error)},
                        {"per_replica", numbers_or_null(g.high_fraction_per_replica)}};
  const runs::GasEffect effect = runs::gas_effect(records, t0);
  j["effect"] = {{"definition",
                  "batches overlapping an episode against the others: their share of the time, "
                  "and the ratios of the mean window density, window temperature and S"},
                 {"time", number_or_null(effect.time)},
                 {"density", number_or_null(effect.density)},
                 {"temperature", number_or_null(effect.temperature)},
                 {"spread", number_or_null(effect.spread)}};
  return j;
}

int run_expansions(const Params& p, int argc, char** argv) {
  const std::string in = p.text("in");
  const runs::MdResult m = runs::read_md_result(in, runs::MdContent::Records);
  check_writable(p.text("out"), "--out");
  const double t0 = m.sys.t0();
  const auto st = runs::expansion_statistics(m.records);

  nlohmann::json j;
  j["meta"] = provenance("expansions", p, argc, argv);
  j["meta"]["source"] = in;
  j["meta"]["definition"] =
      "survival functions P(X >= x) over every replica's listed expansions (every stride-th, "
      "observers/expansion_digest.h; count and open are of all): depth (fraction of x1, open "
      "expansions included), duration and start-to-start waiting time (t0; open expansions and "
      "the time before a replica's first left out); shares: of the averaging time, of the dilute "
      "window's occupation and of S, held by the batches overlapping an expansion deeper than "
      "the depth";
  j["count"] = st.count;
  j["open"] = st.open;
  j["listed"] = st.listed;
  j["averaged_time_t0"] = st.averaged_time / t0;
  j["mean_waiting_t0"] = number_or_null(st.mean_waiting / t0);
  j["depth"] = survival_json(st.depth, 1.0);
  j["duration"] = survival_json(st.duration, t0);
  j["waiting"] = survival_json(st.waiting, t0);
  // What memoryless expansions at the run's rate would give: P(W >= w) = exp(-w / mean).
  std::vector<double> poisson;
  for (double w : st.waiting.x) poisson.push_back(std::exp(-w / st.mean_waiting));
  j["waiting"]["poisson"] = poisson;
  j["shares"] = nlohmann::json::array();
  for (double depth : {observers::ExpansionRecorder::kThreshold, observers::kDeepDepth}) {
    const auto c = runs::carried_share(m.records, depth);
    j["shares"].push_back({{"depth", depth},
                           {"expansions", c.expansions},
                           {"time", number_or_null(c.time)},
                           {"density", number_or_null(c.density)},
                           {"spread", number_or_null(c.spread)}});
  }
  j["gas"] = gas_json(m.records, t0);
  write_file_atomically(p.text("out"), dump_json(j));
  return 0;
}

using K = ParamKind;
const CommandRegistration reg{
    "expansions",
    "distributions of an md result's expansions and multi-commuter episodes, and the shares "
    "the expansions carry",
    {{"in", K::Text, nullptr, "a knudsen md result (or merge)", {}, false, false},
     {"out", K::Text, nullptr, "the distributions and shares (JSON)", {}, false, false}},
    &run_expansions};

}  // namespace
}  // namespace knudsen
