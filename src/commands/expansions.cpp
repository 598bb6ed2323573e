// knudsen expansions: the distributions of an md result's recorded expansions (depth, duration,
// waiting time, as survival functions) and the shares of the window's density and of S that
// the expansions carry (runs/expansion_statistics.h).
#include "observers/expansions.h"

#include <cmath>

#include "common/command.h"
#include "common/error.h"
#include "common/output.h"
#include "common/params.h"
#include "runs/expansion_statistics.h"
#include "runs/md_result.h"
#include "runs/summaries.h"

namespace knudsen {
namespace {

nlohmann::json survival_json(const runs::Survival& s, double unit) {
  std::vector<double> x = s.x;
  for (double& v : x) v /= unit;
  return {{"x", x}, {"p", s.p}};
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
      "runs/expansion_digest.h; count and open are of all): depth (fraction of x1, open "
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
  for (double depth : {observers::ExpansionRecorder::kThreshold, runs::kDeepDepth}) {
    const auto c = runs::carried_share(m.records, depth);
    j["shares"].push_back({{"depth", depth},
                           {"expansions", c.expansions},
                           {"time", number_or_null(c.time)},
                           {"density", number_or_null(c.density)},
                           {"spread", number_or_null(c.spread)}});
  }
  write_file_atomically(p.text("out"), dump_json(j));
  return 0;
}

using K = ParamKind;
const CommandRegistration reg{
    "expansions",
    "distributions of an md result's expansions and the shares they carry",
    {{"in", K::Text, nullptr, "a knudsen md result (or merge)", {}, false, false},
     {"out", K::Text, nullptr, "the distributions and shares (JSON)", {}, false, false}},
    &run_expansions};

}  // namespace
}  // namespace knudsen
