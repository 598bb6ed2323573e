#include "report/report_numbers.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "analysis/measures.h"
#include "analysis/run_data.h"
#include "analysis/work_precision.h"
#include "common/error.h"
#include "common/json_file.h"
#include "report/checks_text.h"
#include "runs/summaries.h"

namespace knudsen::report {

using namespace analysis;
namespace {

double meta_number(const nlohmann::json& meta, const char* key) {
  return meta.contains(key) && meta.at(key).is_number() ? meta.at(key).get<double>() : NAN;
}

void md_numbers(LatexNumbers& out, const std::string& stem, const MdResult& m) {
  const System& s = m.sys;
  out.set(stem, "N", std::to_string(s.N));
  out.exact(stem, "e", s.e);
  out.number(stem, "eps", 1 - s.e * s.e, 3);
  out.number(stem, "Neps", s.N * (1 - s.e * s.e), 2);
  out.exact(stem, "duration", meta_number(m.meta, "averaged_time_t0"), 3);
  // All the replicas averaged: a result merged from shards has more than its first shard's flag.
  const long long replicas = value_at(m.meta, "/replica_count", m.path).get<long long>();
  out.set(stem, "replicas", std::to_string(replicas));
  out.set(stem, "replicasn", counted(replicas, "replica", "replicas"));
  out.exact(stem, "transient", value_at(m.meta, "/params/transient", m.path).get<double>(), 3);
  out.number(stem, "wall", meta_number(m.meta, "wall_seconds"), 3);
  out.number(stem, "collisions", meta_number(m.meta, "collisions"), 3);
  out.number(stem, "rate", meta_number(m.meta, "collisions_per_second"), 2);
  out.number(stem, "cpu", meta_number(m.meta, "cpu_seconds"), 3);
  out.number(stem, "cpurate", meta_number(m.meta, "collisions_per_cpu_second"), 3);
  out.number(stem, "xone", s.x1_packed(), 4);
  const Window w = dilute_window(s);
  out.number(stem, "winhi", w.hi, 3);
  // The run's summaries: X_err, the larger of blocking and replica scatter, and converged.
  const Estimate n = md_summary(m, "dilute_n");
  out.pm(stem, "ndil", n.value, n.err);
  out.set(stem, "ndilconv", n.converged ? "converged" : "not converged");
  out.number(stem, "ndilK", commuter_density(s), 6);
  out.number(stem, "ndilC", commuter_centre_density(s), 6);
  out.number(stem, "ndilCsig", (n.value - commuter_centre_density(s)) / n.err, 2);
  out.number(stem, "ndilKsig", (n.value - commuter_density(s)) / n.err, 2);
  out.number(stem, "ndilrel", n.err / n.value, 2);
  // Which Knudsen-gas formula the measured dilute density fits, within 3 standard errors.
  const bool fitsC = std::abs(n.value - commuter_centre_density(s)) <= 3 * n.err;
  const bool fitsK = std::abs(n.value - commuter_density(s)) <= 3 * n.err;
  out.set(stem, "ndilCfits", fitsC ? "within" : "outside");
  out.set(stem, "ndilKfits", fitsK ? "within" : "outside");
  const Estimate T = md_summary(m, "plateau_T");
  out.set(stem, "Tdilconv", T.converged ? "converged" : "not converged");
  out.pm(stem, "Tdil", T.value, T.err);
  out.number(stem, "Tdilrel", T.err / T.value, 2);
  out.number(stem, "Tfn", footnote27_temperature(s), 4);
  out.number(stem, "Tlin", 1 - (s.N - 1) * (1 - s.e), 4);
  out.number(stem, "Tfnsig", (T.value - footnote27_temperature(s)) / T.err, 2);
  const Estimate S = md_summary(m, "spread_S");
  out.pm(stem, "spread", S.value, S.err);
  out.set(stem, "spreadconv", S.converged ? "converged" : "not converged");
  out.number(stem, "Eargmax", argmax_position(m.x, m.E), 4);
  out.number(stem, "Einside", argmax_position(m.x, m.E) - s.x1_packed(), 2);
  out.number(stem, "xhalf", first_reaching(m.x, m.n, 0.5).value_or(NAN), 4);
  // The boundary region of the density's rise (measures.h), whose length is the resolution at
  // which the claims judge positions at the cluster's edge (tolerances.h).
  const Window b = boundary_region(m);
  out.number(stem, "boundarylo", b.lo, 4);
  out.number(stem, "boundaryhi", b.hi, 4);
  out.number(stem, "boundarywidth", b.hi - b.lo, 2);
  if (!m.trace_x_cm.empty()) {
    out.number(stem, "xcmmax", max_x_cm(m), 6);
    out.exact(stem, "xcmbound", x_cm_bound(s));
  }
}

// The cost of one MD run, its error and the cost of the paper's length here.
struct MdCost {
  double averaged_t0 = NAN, per_replica_t0 = NAN, collisions = NAN, cpu = NAN, per_t0 = NAN,
         per_cpu_second = NAN;
  // CPU seconds for kPaperT0 of averaging at this run's CPU per averaged t0, plus this run's
  // transients
  double paper_cpu = NAN;
  double transient_t0 = 0;  // simulated and discarded, summed over the replicas
};
constexpr double kPaperT0 = 5e7;

MdCost md_cost(const MdResult& m) {
  MdCost c;
  c.averaged_t0 = meta_number(m.meta, "averaged_time_t0");
  c.per_replica_t0 = meta_number(m.meta, "averaged_time_per_replica_t0");
  c.collisions = meta_number(m.meta, "collisions");
  c.cpu = meta_number(m.meta, "cpu_seconds");
  c.per_cpu_second = meta_number(m.meta, "collisions_per_cpu_second");
  if (!std::isfinite(c.per_cpu_second)) c.per_cpu_second = c.collisions / c.cpu;
  const double replicas =
      m.meta.contains("replica_count") ? m.meta.at("replica_count").get<double>() : 1.0;
  double transient = 0;
  if (m.meta.contains("params") && m.meta.at("params").contains("transient"))
    transient = m.meta.at("params").at("transient").get<double>();
  c.transient_t0 = replicas * transient;
  // meta.collisions counts the averaging's collisions only; meta.cpu_seconds_transient is the
  // transients' share of the CPU time (absent from older results, which then count it as
  // averaging).
  c.per_t0 = c.collisions / c.averaged_t0;
  double transient_cpu = meta_number(m.meta, "cpu_seconds_transient");
  if (!std::isfinite(transient_cpu)) transient_cpu = 0;
  c.paper_cpu = kPaperT0 * (c.cpu - transient_cpu) / c.averaged_t0 + transient_cpu;
  return c;
}

std::string plateau_text(const nlohmann::json& meta, const char* q) {
  const nlohmann::json* e = meta.contains("errors") ? &meta.at("errors") : nullptr;
  if (!e || !e->contains("plateau_reached") || !e->contains("bins_visited")) return "--";
  const auto& pr = e->at("plateau_reached");
  if (!pr.contains(q)) return "--";
  return std::to_string(pr.at(q).get<long long>()) + "/" +
         std::to_string(e->at("bins_visited").get<long long>());
}

// One row of the cost table: scene & N & e & averaged t0 & transient t0 (all replicas) &
// collisions & CPU s & rel. err. n &
// rel. err. T & plateau n & plateau T & CPU hours for 5e7 t0.
std::string cost_row(const std::string& stem, const MdResult& m) {
  const MdCost c = md_cost(m);
  const Window w = dilute_window(m.sys);
  const Estimate n = window_mean(m.x, m.n, m.n_err, w);
  const Estimate T = window_mean(m.x, m.T, m.T_err, w);
  auto num = [](double v, int d = 2) { return "$" + latex_number(v, d) + "$"; };
  return "\\texttt{" + latex_text(stem) + "} & " + std::to_string(m.sys.N) + " & $" +
         latex_exact(m.sys.e) + "$ & " + num(c.averaged_t0) + " & " + num(c.transient_t0) + " & " +
         num(c.collisions) + " & " + num(c.cpu) + " & " + num(n.err / n.value) + " & " +
         num(T.err / T.value) + " & " + plateau_text(m.meta, "n") + " & " +
         plateau_text(m.meta, "T") + " & " + num(c.paper_cpu / 3600) + "\\\\\n";
}

// One row of the dilute-density table: scene & measured & 1/(L/d-(N-1)) & sigmas & 1/(L/d-N) &
// sigmas.
std::string dilute_row(const std::string& stem, const MdResult& m) {
  const Estimate n = md_summary(m, "dilute_n");
  const double K = commuter_density(m.sys), Cc = commuter_centre_density(m.sys);
  return "\\texttt{" + latex_text(stem) + "} & $" + latex_pm(n.value, n.err) + "$ & " +
         (n.converged ? "yes" : "\\textbf{no}") + " & $" + latex_number(K, 5) + "$ & $" +
         latex_number((n.value - K) / n.err, 2) + "$ & $" + latex_number(Cc, 5) + "$ & $" +
         latex_number((n.value - Cc) / n.err, 2) + "$\\\\\n";
}

void model_numbers(LatexNumbers& out, const std::string& stem, const ModelData& m) {
  out.number(stem, "C", meta_number(m.meta, "C"), 3);  // its jackknife error is ~20 %
  out.number(stem, "nzero", meta_number(m.meta, "n0"), 4);
  out.number(stem, "p", meta_number(m.meta, "p"), 4);
  out.number(stem, "spread", model_spread(m), 3);
  out.number(stem, "mass", model_mass(m), 7);
  // Where the model's cluster begins: T̃ below round-off (closed form) or x̃1 (shooting, hybrid).
  double x1 = meta_number(m.meta, "x_T_below_roundoff");
  if (!std::isfinite(x1)) x1 = meta_number(m.meta, "x1");
  out.number(stem, "xone", x1, 4);
  if (!m.n.empty()) out.number(stem, "nmax", *std::max_element(m.n.begin(), m.n.end()), 3);
  out.number(stem, "xhalf", first_reaching(m.x, m.n, 0.5).value_or(NAN), 4);
  const double lnTL = meta_number(m.meta, "lnT_L");
  if (std::isfinite(lnTL)) {
    out.number(stem, "logTL", lnTL / std::log(10.0), 4);
  }
  const double sv = meta_number(m.meta, "s");
  if (std::isfinite(sv)) {
    out.number(stem, "s", sv, 4);
    out.number(stem, "u", sv * m.sys.N / 2, 4);
    // The particle index and position where T̃ falls below the double round-off 2^-53.
    out.number(stem, "mroundoff", std::log(std::pow(2.0, 53)) / sv, 3);
  }
  if (m.meta.contains("fit") && m.meta.at("fit").is_object()) {
    const auto& f = m.meta.at("fit");
    out.number(stem, "fitrms", meta_number(f, "rms_residual"), 2);
    // C's one error (the jackknife over the MD replicas) and, labelled as such in the text, the
    // fit's own error from its weights (for the uniform fit, from the residuals) and its Birge
    // scaling.
    const Estimate C = fitted_C(m);
    out.number(stem, "Cerr", C.err, 2);
    out.set(stem, "Cconverged", C.converged ? "converged" : "not converged");
    out.number(stem, "Cerrfit", meta_number(f, "C_err_fit"), 2);
    out.number(stem, "Cerrscaled", meta_number(f, "C_err_scaled"), 2);
    out.number(stem, "chired", meta_number(f, "chi2_reduced"), 2);
    out.set(stem, "fitweights", f.value("weights", std::string("?")));
  }
}

void hydro_bench_numbers(LatexNumbers& out, const nlohmann::json& j) {
  const std::string st = "hwp";
  out.number(st, "exactcpu", meta_number(j.at("exact"), "cpu_seconds"), 2);
  out.number(st, "exactpoints", meta_number(j.at("exact"), "points"), 3);
  out.exact(st, "C", meta_number(j.at("problem"), "C"), 3);
  out.set(st, "N", std::to_string(j.at("problem").value("N", 0)));
  out.exact(st, "e", meta_number(j.at("problem"), "e"));
  const auto& sh = j.at("shooting");
  if (sh.empty()) return;
  double cmin = INFINITY, cmax = 0;
  for (const auto& r : sh) {
    cmin = std::min(cmin, meta_number(r, "cpu_seconds"));
    cmax = std::max(cmax, meta_number(r, "cpu_seconds"));
  }
  const auto& loose = sh.front();
  const auto& tight = sh.back();
  out.number(st, "cpumin", cmin, 2);
  out.number(st, "cpumax", cmax, 2);
  out.exact(st, "rtolloose", meta_number(loose, "rtol"));
  out.exact(st, "rtoltight", meta_number(tight, "rtol"));
  out.number(st, "errTloose", meta_number(loose, "error_T"), 2);
  out.number(st, "errTtight", meta_number(tight, "error_T"), 2);
  out.number(st, "errnloose", meta_number(loose, "error_n"), 2);
  out.number(st, "errntight", meta_number(tight, "error_n"), 2);
  out.number(st, "cpuloose", meta_number(loose, "cpu_seconds"), 2);
  out.number(st, "cputight", meta_number(tight, "cpu_seconds"), 2);
  out.number(st, "fevloose", meta_number(loose, "function_evaluations"), 2);
  out.number(st, "fevtight", meta_number(tight, "function_evaluations"), 2);
  out.number(st, "ratiotight",
             meta_number(tight, "cpu_seconds") / meta_number(j.at("exact"), "cpu_seconds"), 2);
}

// The macro keys of the MD work-precision series, spelled out: per protocol (exact averages
// "ex", snapshots "sn") and per quantity (n, T over the profile; ndil, Tdil in the dilute region)
// the error of the shortest and the longest run and the log-log slope against CPU time.
struct SeriesKeys {
  const char *first, *last, *slope;
};
constexpr SeriesKeys kSeriesKeys[2][4] = {{{"exnfirst", "exnlast", "exnslope"},
                                           {"exTfirst", "exTlast", "exTslope"},
                                           {"exndilfirst", "exndillast", "exndilslope"},
                                           {"exTdilfirst", "exTdillast", "exTdilslope"}},
                                          {{"snnfirst", "snnlast", "snnslope"},
                                           {"snTfirst", "snTlast", "snTslope"},
                                           {"snndilfirst", "snndillast", "snndilslope"},
                                           {"snTdilfirst", "snTdillast", "snTdilslope"}}};
struct RunKeys {
  const char *durfirst, *durlast, *cpufirst, *cpulast;
};
constexpr RunKeys kRunKeys[2] = {{"exdurfirst", "exdurlast", "excpufirst", "excpulast"},
                                 {"sndurfirst", "sndurlast", "sncpufirst", "sncpulast"}};
// Per quantity: the snapshots' error over the exact averages' (shortest, longest run), and the
// CPU time the snapshots need to reach the shortest exact run's error, and its ratio to that.
struct CompareKeys {
  const char *ratiofirst, *ratiolast, *matchcpu, *matchratio;
};
constexpr CompareKeys kCompareKeys[4] = {
    {"rationfirst", "rationlast", "matchncpu", "matchnratio"},
    {"ratioTfirst", "ratioTlast", "matchTcpu", "matchTratio"},
    {"rationdilfirst", "rationdillast", "matchndilcpu", "matchndilratio"},
    {"ratioTdilfirst", "ratioTdillast", "matchTdilcpu", "matchTdilratio"}};

void md_bench_numbers(LatexNumbers& out, const nlohmann::json& j) {
  const std::string st = "mdwp";
  const auto& meta = j.at("meta");
  out.set(st, "N", std::to_string(meta.value("N", 0)));
  out.exact(st, "e", meta_number(meta, "e"));
  out.number(st, "reft", meta_number(meta, "reference_t0"), 2);
  out.number(st, "refcpu", meta_number(meta, "reference_cpu_seconds"), 2);
  out.number(st, "referr", meta_number(meta, "reference_error_n"), 2);
  out.number(st, "referrdil", meta_number(meta, "reference_error_n_dilute"), 2);
  out.set(st, "dilutebins", std::to_string(meta.value("dilute_bins", 0)));
  out.number(st, "transient", meta_number(meta, "transient_t0"), 3);
  const char* qs[] = {"error_n", "error_T", "error_n_dilute", "error_T_dilute"};
  WorkPrecisionSeries ser[2];  // 0: exact averages, 1: snapshots
  for (const auto& r : j.at("series")) {
    WorkPrecisionSeries& s = ser[r.value("snapshot_every_t0", 0.0) > 0 ? 1 : 0];
    s.dur.push_back(meta_number(r, "duration_t0"));
    s.cpu.push_back(meta_number(r, "cpu_seconds"));
    for (int q = 0; q < 4; ++q) s.err[q].push_back(meta_number(r, qs[q]));
  }
  for (int p = 0; p < 2; ++p) {
    const WorkPrecisionSeries& s = ser[p];
    if (s.dur.empty()) continue;
    const std::size_t a = 0, b = s.dur.size() - 1;
    out.number(st, kRunKeys[p].durfirst, s.dur[a], 2);
    out.number(st, kRunKeys[p].durlast, s.dur[b], 2);
    out.number(st, kRunKeys[p].cpufirst, s.cpu[a], 2);
    out.number(st, kRunKeys[p].cpulast, s.cpu[b], 2);
    for (int q = 0; q < 4; ++q) {
      out.number(st, kSeriesKeys[p][q].first, s.err[q][a], 2);
      out.number(st, kSeriesKeys[p][q].last, s.err[q][b], 2);
      out.number(st, kSeriesKeys[p][q].slope, loglog_slope(s.cpu, s.err[q]), 2);
    }
  }
  // The same durations, the paper's protocol against ours.
  if (ser[0].dur.size() == ser[1].dur.size() && !ser[0].dur.empty()) {
    const std::size_t b = ser[0].dur.size() - 1;
    for (int q = 0; q < 4; ++q) {
      out.number(st, kCompareKeys[q].ratiofirst, ser[1].err[q][0] / ser[0].err[q][0], 2);
      out.number(st, kCompareKeys[q].ratiolast, ser[1].err[q][b] / ser[0].err[q][b], 2);
      const double cpu = cpu_to_reach(ser[1], q, ser[0].err[q][0]);
      out.number(st, kCompareKeys[q].matchcpu, cpu, 2);
      out.number(st, kCompareKeys[q].matchratio, cpu / ser[0].cpu[0], 2);
    }
    out.number(st, "cpuratiolast", ser[1].cpu[b] / ser[0].cpu[b], 2);
  }
}

// The data files the report reads: the MD scenes of the checks, and what paper/checks.json's
// "report" and "benchmarks" name.
struct ModelRun {
  std::string stem, md;  // md: the scene whose dilute density its ñ(0) is set against, or ""
};
struct WidthScene {
  std::string md, hydro;
};
struct Manifest {
  std::vector<std::string> md;
  std::set<std::string> traces;  // the x_CM trace scenes: a fixed window at every fidelity
  std::vector<ModelRun> models;
  std::vector<WidthScene> widths;
  std::string hydro_bench, md_bench;
};

std::string text_at(const nlohmann::json& j, const char* key, const std::string& where) {
  if (!j.contains(key) || !j.at(key).is_string())
    throw UsageError("check plan: " + where + " needs a string \"" + key + "\"");
  return j.at(key).get<std::string>();
}

Manifest read_manifest(const nlohmann::json& plan) {
  Manifest m;
  std::set<std::string> md;
  for (const auto& c : plan.at("checks")) {
    if (!c.contains("md")) continue;
    const std::string stem = text_at(c, "md", "a check naming md data");
    md.insert(stem);
    if (c.value("kind", "") == "x-cm-bound") m.traces.insert(stem);
  }
  m.md.assign(md.begin(), md.end());
  const auto report = plan.value("report", nlohmann::json::object());
  const auto models = report.value("models", nlohmann::json::object());
  for (const auto& [stem, scene] : models.items())
    m.models.push_back({stem, scene.is_string() ? scene.get<std::string>() : ""});
  const auto widths = report.value("widths", nlohmann::json::array());
  for (const auto& w : widths) {
    m.widths.push_back({text_at(w, "md", "report.widths"), text_at(w, "hydro", "report.widths")});
  }
  const auto bench = plan.value("benchmarks", nlohmann::json::object());
  m.hydro_bench = bench.value("hydro", "");
  m.md_bench = bench.value("md", "");
  return m;
}

using MdRuns = std::map<std::string, MdResult>;

// The cost table and the CPU time of the MD scenes, measured and for the paper's length.
void cost_numbers(LatexNumbers& out, const MdRuns& runs, const std::set<std::string>& traces) {
  std::string table;
  double scene_cpu = 0, paper_cpu = 0;
  for (const auto& [stem, m] : runs) {
    table += cost_row(stem, m);
    scene_cpu += meta_number(m.meta, "cpu_seconds");
    const MdCost c = md_cost(m);
    if (!traces.count(stem)) paper_cpu += c.paper_cpu;
    out.number(stem, "paperhours", c.paper_cpu / 3600, 2);
    out.number(stem, "pert0", c.per_t0, 3);
  }
  out.set("cost", "table", table);
  out.number("cost", "scenecpu", scene_cpu, 3);
  out.number("cost", "paperhours", paper_cpu / 3600, 2);
  out.number("cost", "paperT", kPaperT0, 2);
}

// The rare-event table: per MD scene its expansions (beyond 0.1 of x1), the deep ones (beyond
// 0.5) and those into the dilute window, the deepest, and the averaging time (in all, t0) a 1%
// error on dilute_n and on spread_S needs, beside this build's time.
void rare_numbers(LatexNumbers& out, const MdRuns& runs) {
  std::string table;
  auto at = [](const nlohmann::json& j, const char* p) {
    const auto ptr = nlohmann::json::json_pointer(p);
    return j.contains(ptr) && j.at(ptr).is_number() ? j.at(ptr).get<double>() : NAN;
  };
  for (const auto& [stem, m] : runs) {
    if (!m.meta.contains("expansions")) continue;
    const auto& x = m.meta.at("expansions");
    auto num = [](double v, int d = 2) { return "$" + latex_number(v, d) + "$"; };
    auto count = [](double v) { return "$" + latex_exact(v, 3) + "$"; };
    table += "\\texttt{" + latex_text(stem) + "} & " + count(at(x, "/count")) + " & " +
             count(at(x, "/deep/count")) + " & " + count(at(x, "/deep/into_window")) + " & " +
             num(at(x, "/deep/deepest")) + " & " + num(at(m.meta, "/averaged_time_t0")) + " & " +
             num(at(m.meta, "/observables/dilute_n/time_for_1pct_t0")) + " & " +
             num(at(m.meta, "/observables/spread_S/time_for_1pct_t0")) + "\\\\\n";
  }
  out.set("rare", "table", table);
}

// The dilute-density table and how many scenes each Knudsen-gas formula fits within 3σ.
void dilute_numbers(LatexNumbers& out, const MdRuns& runs) {
  std::string table;
  int fitsC = 0, fitsK = 0, converged = 0;
  for (const auto& [stem, m] : runs) {
    table += dilute_row(stem, m);
    // Only a converged value counts for either formula.
    const Estimate n = md_summary(m, "dilute_n");
    if (!n.converged) continue;
    ++converged;
    fitsC += std::abs(n.value - commuter_centre_density(m.sys)) <= 3 * n.err;
    fitsK += std::abs(n.value - commuter_density(m.sys)) <= 3 * n.err;
  }
  out.set("dilute", "converged", std::to_string(converged));
  out.set("dilute", "table", table);
  out.set("dilute", "scenes", std::to_string(runs.size()));
  out.set("dilute", "fitsC", std::to_string(fitsC));
  out.set("dilute", "fitsK", std::to_string(fitsK));
  // The same counts in words: "none of the 7 MD scenes", "1 lies", "2 lie".
  auto some = [](int n) { return n == 0 ? std::string("none") : std::to_string(n); };
  const std::string of = some(converged) + " of the " + std::to_string(runs.size()) + " MD scenes";
  out.set("dilute", "convergedof", of);
  out.set("dilute", "fitsCn", some(fitsC));
  out.set("dilute", "fitsKn", some(fitsK));
  out.set("dilute", "fitsCverb", plural(fitsC, "lies", "lie"));
  out.set("dilute", "verdict",
          converged == 0
              ? "The dilute density converged in " + of +
                    ", so this build tests neither one rod over $L/d-N$, the range of its "
                    "centre, nor one rod over the free length $L/d-(N-1)$"
              : "Where the dilute density converged (" + of +
                    "), it is one rod over $L/d-N$, the range of its centre, in " + some(fitsC) +
                    " of them and over the free length $L/d-(N-1)$ in " + some(fitsK));
  out.set("dilute", "abstract",
          converged == 0
              ? "The dilute density converged in " + of +
                    " at this fidelity, so none of them can test one rod over the range of its "
                    "centre, $1/(L/d-N)$."
              : "The dilute density converged in " + of +
                    ", and lies within three errors of "
                    "one rod over the range of its centre, $1/(L/d-N)$, in " +
                    some(fitsC) + " of them.");
}

// Each model run's numbers, and its ñ(0) against the MD dilute density of its scene.
void model_section(LatexNumbers& out, const std::vector<ModelRun>& models, const MdRuns& runs,
                   const DataLocation& where) {
  for (const auto& mr : models) {
    const ModelData mo = load_model(where.path(mr.stem));
    model_numbers(out, mr.stem, mo);
    const auto it = runs.find(mr.md);
    const double n0 = meta_number(mo.meta, "n0");
    if (it == runs.end() || !std::isfinite(n0)) continue;
    // The dilute density and its one error, the run's summary (the one the report quotes).
    const Estimate n = md_summary(it->second, "dilute_n");
    out.number(mr.stem, "nzeroratio", n0 / n.value, 3);
    out.number(mr.stem, "nzerosig", (n0 - n.value) / n.err, 2);
    out.set(mr.stem, "nzerowhere", n0 > n.value ? "above" : "below");
  }
}

// The MD transition width of each width scene, its summary spread_S over its replicas, beside
// the hydro one.
std::vector<WidthRow> width_numbers(LatexNumbers& out, const std::vector<WidthScene>& widths,
                                    const DataLocation& where, MdRuns& all) {
  std::vector<WidthRow> rows;
  for (const auto& w : widths) {
    if (!all.count(w.md)) all.emplace(w.md, load_md(where.path(w.md)));
    const MdResult& m = all.at(w.md);
    const Estimate S = md_summary(m, "spread_S");
    ModelData model = load_model(where.path(w.hydro));
    const double hydro = model_spread(model);
    const int replicas = value_at(m.meta, "/replica_count", m.path).get<int>();
    std::vector<double> own;
    const auto records = runs::read_md_result(m.path, runs::MdContent::Records).records;
    for (const auto& v : runs::replica_values(records, m.sys, m.bin * m.sys.d, "spread_S"))
      own.push_back(v.value);
    rows.push_back({m.sys.e, S.value, S.err, hydro, S.converged, replicas, own, std::move(model)});
    out.pm(w.md, "width", S.value, S.err);
    out.number(w.md, "widthhydro", hydro, 3);
  }
  // Said once for all the scenes when they agree: "its 8 replicas", "none of the three converged".
  std::vector<std::string> reps, conv;
  for (const auto& r : rows) {
    reps.push_back(std::to_string(r.replicas));
    if (r.md_converged) conv.push_back("$e=" + latex_exact(r.e) + "$");
  }
  const bool same = std::all_of(rows.begin(), rows.end(),
                                [&](const WidthRow& r) { return r.replicas == rows[0].replicas; });
  const long long last = rows.empty() ? 0 : rows.back().replicas;
  out.set("width", "replicas",
          (same && !rows.empty() ? std::to_string(last) : latex_join(reps)) + " " +
              plural(same ? last : 2, "replica", "replicas"));
  const std::string how_many = number_word(static_cast<long long>(rows.size()));
  out.set("width", "conv",
          conv.empty()                 ? "none of the " + how_many + " converged"
          : conv.size() == rows.size() ? "all " + how_many + " converged"
                                       : "converged only for " + latex_join(conv));
  return rows;
}

// The wall and CPU time of every MD run the report reads.
// The runs beyond the scenes (replicas of Fig. 4 kept apart) are named only when there are any.
void md_time_numbers(LatexNumbers& out, const MdRuns& all, std::size_t scenes) {
  double wall = 0, cpu = 0;
  for (const auto& [stem, m] : all) {
    wall += meta_number(m.meta, "wall_seconds");
    cpu += meta_number(m.meta, "cpu_seconds");
  }
  out.number("all", "mdwall", wall, 3);
  out.number("all", "mdcpu", cpu, 3);
  out.set("all", "mdcpuextra",
          all.size() == scenes
              ? ""
              : " ($" + latex_number(cpu, 3) + "$\\,s with the replicas of Fig.~4)");
}

// The outcome of every check, as the report's table.
void check_numbers(LatexNumbers& out, const nlohmann::json& plan, const DataLocation& where) {
  const auto checks = run_plan(plan, where);
  int passed = 0, failed = 0, unsettled = 0;
  std::string table;
  for (const auto& c : checks) {
    (!c.converged ? unsettled : c.passed ? passed : failed)++;
    const std::string stem = where.stem_of(c.file);
    table += latex_text(c.figure) +
             (stem.empty() ? std::string() : "\\newline\\texttt{" + latex_text(stem) + "}") +
             " & " + check_quantity_latex(c) + " & $" + latex_number(c.value, 5) + "$ & $" +
             latex_number(c.expected, 5) + "$ & $" + latex_number(c.tolerance, 2) + "$ & " +
             (!c.converged ? "not converged"
              : c.passed   ? "pass"
                           : "\\textbf{FAIL}") +
             "\\\\\n";
  }
  out.set("checks", "passed", std::to_string(passed));
  out.set("checks", "failed", std::to_string(failed));
  out.set("checks", "notconverged", std::to_string(unsettled));
  out.set("checks", "total", std::to_string(checks.size()));
  out.set("checks", "failedn", failed == 0 ? "none" : std::to_string(failed));
  // The checks left open, if any, as the end of the sentence that counts them.
  out.set("checks", "open",
          unsettled == 0   ? std::string()
          : unsettled == 1 ? "; the other one is open, the quantity it checks not being converged "
                             "at this fidelity (an error not established settles nothing)"
                           : "; the other " + std::to_string(unsettled) +
                                 " are open, the quantities they check not being converged at "
                                 "this fidelity (an error not established settles nothing)");
  out.set("checks", "table", table);
}

}  // namespace

ReportNumbers collect_report_numbers(const nlohmann::json& plan, const DataLocation& where) {
  const Manifest files = read_manifest(plan);
  ReportNumbers r;
  r.md_scenes = files.md;
  MdRuns scenes;
  for (const auto& stem : files.md) {
    scenes.emplace(stem, load_md(where.path(stem)));
    md_numbers(r.numbers, stem, scenes.at(stem));
  }
  cost_numbers(r.numbers, scenes, files.traces);
  dilute_numbers(r.numbers, scenes);
  rare_numbers(r.numbers, scenes);
  model_section(r.numbers, files.models, scenes, where);
  MdRuns all = scenes;
  r.widths = width_numbers(r.numbers, files.widths, where, all);
  md_time_numbers(r.numbers, all, scenes.size());
  if (!files.hydro_bench.empty())
    hydro_bench_numbers(r.numbers,
                        read_json_file(where.path(files.hydro_bench), "benchmark result"));
  if (!files.md_bench.empty())
    md_bench_numbers(r.numbers, read_json_file(where.path(files.md_bench), "benchmark result"));
  check_numbers(r.numbers, plan, where);
  return r;
}

std::string width_table(const std::vector<WidthRow>& rows) {
  std::string t =
      "# e S_md S_md_err S_hydro replicas converged (S: rods left of the close-packed "
      "boundary)\n";
  char b[160];
  for (const auto& w : rows) {
    std::snprintf(b, sizeof b, "%.8g %.8g %.8g %.8g %d %d\n", w.e, w.md, w.md_err, w.hydro,
                  w.replicas, w.md_converged ? 1 : 0);
    t += b;
  }
  return t;
}

}  // namespace knudsen::report
