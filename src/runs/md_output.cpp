#include "runs/md_output.h"

#include <cmath>

#include "common/error.h"
#include "common/output.h"
#include "observers/exact_profile.h"

namespace knudsen::runs {

namespace {

nlohmann::json configurations_to_json(const std::vector<Configuration>& cs, double time_unit) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& c : cs) a.push_back({{"t", c.t / time_unit}, {"x", c.x}, {"v", c.v}});
  return a;
}

}  // namespace

nlohmann::json record_to_json(const ReplicaRecord& r) {
  std::vector<double> t0, t1, t2, ex;
  for (const auto& s : r.totals) {
    t0.push_back(s.time);
    t1.push_back(s.vel);
    t2.push_back(s.vel2);
    ex.push_back(s.exchange);
  }
  return {{"index", r.index},
          {"seed", r.seed},
          {"averaged_time", r.averaged_time},
          {"simulated_time", r.simulated_time},
          {"cpu_seconds", r.cpu_seconds},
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
          {"snapshots", configurations_to_json(r.configurations, 1.0)}};
}

ReplicaRecord record_from_json(const nlohmann::json& j, const std::string& source) {
  try {
    ReplicaRecord r;
    r.index = j.at("index").get<int>();
    r.seed = j.at("seed").get<std::uint64_t>();
    r.averaged_time = j.at("averaged_time").get<double>();
    r.simulated_time = j.at("simulated_time").get<double>();
    r.cpu_seconds = j.at("cpu_seconds").get<double>();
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
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw UsageError(source + ": not a knudsen md result (" + e.what() + ")");
  }
}

void write_results(nlohmann::json& j, const std::vector<ReplicaRecord>& records,
                   const engine::System& sys, double bin) {
  const observers::ExactProfile geometry(sys.L, bin, 1.0);
  std::vector<double> x, w;
  for (int k = 0; k < geometry.bins(); ++k) {
    w.push_back(geometry.bin_size(k));
    x.push_back(geometry.bin_lo(k) + 0.5 * w.back());
  }
  const Combined c = combine(records, x, w);
  j["profile"] = {{"x", c.x},
                  {"n", c.n},
                  {"n_err", c.n_err},
                  {"T", numbers_or_null(c.T)},
                  {"T_err", numbers_or_null(c.T_err)},
                  {"u", numbers_or_null(c.u)},
                  {"u_err", numbers_or_null(c.u_err)},
                  {"E_exch", c.E},
                  {"E_exch_err", c.E_err}};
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
  double cpu = 0;
  for (const auto& r : records) {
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
  m["collisions_per_cpu_second"] = collisions / std::max(cpu, 1e-9);
  m["averaged_time_t0"] = c.averaged_time / t0;
  const bool all = c.n_converged == c.bins_visited && c.T_converged == c.bins_visited;
  m["errors"] = {
      {"method",
       "batch means of 1024 batches per replica with automatic blocking "
       "(Flyvbjerg-Petersen levels, Jonsson's test); replicas combined as independent"},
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
  const std::vector<std::string> names = {"x", "n",     "n_err",  "T",         "T_err",
                                          "u", "u_err", "E_exch", "E_exch_err"};
  std::vector<std::vector<double>> cols;
  for (const auto& n : names) cols.push_back(numbers_or_nan(j.at("profile").at(n)));
  std::vector<const std::vector<double>*> ptrs;
  for (const auto& c : cols) ptrs.push_back(&c);
  return csv_table(
      {std::string("knudsen ") + j["meta"]["command"].get<std::string>() + " " + version(),
       "params " + j["meta"]["params"].dump()},
      names, ptrs);
}

}  // namespace knudsen::runs
