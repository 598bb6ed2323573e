#include "pipeline/report_numbers.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "common/json_file.h"
#include "pipeline/measures.h"
#include "pipeline/run_data.h"

namespace knudsen::pipeline {
namespace {

double meta_number(const nlohmann::json& meta, const char* key) {
  return meta.contains(key) && meta.at(key).is_number() ? meta.at(key).get<double>() : NAN;
}

void md_numbers(LatexNumbers& out, const std::string& stem, const MdResult& m) {
  const System& s = m.sys;
  out.set(stem, "N", std::to_string(s.N));
  out.number(stem, "e", s.e, 6);
  out.number(stem, "eps", 1 - s.e * s.e, 3);
  out.number(stem, "Neps", s.N * (1 - s.e * s.e), 2);
  out.number(stem, "duration", meta_number(m.meta, "averaged_time_t0"), 3);
  out.set(stem, "replicas",
          std::to_string(value_at(m.meta, "/params/replicas", m.path).get<long long>()));
  out.number(stem, "transient", value_at(m.meta, "/params/transient", m.path).get<double>(), 3);
  out.number(stem, "wall", meta_number(m.meta, "wall_seconds"), 3);
  out.number(stem, "collisions", meta_number(m.meta, "collisions"), 3);
  out.number(stem, "rate", meta_number(m.meta, "collisions_per_second"), 2);
  out.number(stem, "cpu", meta_number(m.meta, "cpu_seconds"), 3);
  out.number(stem, "cpurate", meta_number(m.meta, "collisions_per_cpu_second"), 3);
  out.number(stem, "xone", s.x1_packed(), 4);
  const Window w = dilute_window(s);
  out.number(stem, "winhi", w.hi, 3);
  const Estimate n = window_mean(m.x, m.n, m.n_err, w);
  out.pm(stem, "ndil", n.value, n.err);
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
  const Estimate T = window_mean(m.x, m.T, m.T_err, w);
  out.pm(stem, "Tdil", T.value, T.err);
  out.number(stem, "Tdilrel", T.err / T.value, 2);
  out.number(stem, "Tfn", footnote27_temperature(s), 4);
  out.number(stem, "Tlin", 1 - (s.N - 1) * (1 - s.e), 4);
  out.number(stem, "Tfnsig", (T.value - footnote27_temperature(s)) / T.err, 2);
  const Estimate S = md_spread(m);
  out.pm(stem, "spread", S.value, S.err);
  out.number(stem, "Eargmax", argmax_position(m.x, m.E), 4);
  out.number(stem, "Einside", argmax_position(m.x, m.E) - s.x1_packed(), 2);
  out.number(stem, "xhalf", first_reaching(m.x, m.n, 0.5).value_or(NAN), 4);
  if (!m.trace_x_cm.empty()) {
    out.number(stem, "xcmmax", max_x_cm(m), 6);
    out.number(stem, "xcmbound", x_cm_bound(s), 6);
  }
}

// The cost of one MD run, its error and the cost of the paper's length here.
struct MdCost {
  double averaged_t0 = NAN, per_replica_t0 = NAN, collisions = NAN, cpu = NAN, per_t0 = NAN,
         per_cpu_second = NAN;
  double paper_cpu = NAN;  // CPU seconds for kPaperT0 of averaging at this run's rates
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
  // Collisions per t0 over everything simulated (every replica's transient included, as in the
  // CPU time).
  const double replicas =
      m.meta.contains("replica_count") ? m.meta.at("replica_count").get<double>() : 1.0;
  double transient = 0;
  if (m.meta.contains("params") && m.meta.at("params").contains("transient"))
    transient = m.meta.at("params").at("transient").get<double>();
  c.per_t0 = c.collisions / (c.averaged_t0 + replicas * transient);
  c.paper_cpu = kPaperT0 * c.per_t0 / c.per_cpu_second;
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

// One row of the cost table: scene & N & e & averaged t0 & collisions & CPU s & rel. err. n &
// rel. err. T & plateau n & plateau T & CPU hours for 5e7 t0.
std::string cost_row(const std::string& stem, const MdResult& m) {
  const MdCost c = md_cost(m);
  const Window w = dilute_window(m.sys);
  const Estimate n = window_mean(m.x, m.n, m.n_err, w);
  const Estimate T = window_mean(m.x, m.T, m.T_err, w);
  auto num = [](double v, int d = 2) { return "$" + latex_number(v, d) + "$"; };
  return "\\texttt{" + latex_text(stem) + "} & " + std::to_string(m.sys.N) + " & $" +
         latex_number(m.sys.e, 6) + "$ & " + num(c.averaged_t0) + " & " + num(c.collisions) +
         " & " + num(c.cpu) + " & " + num(n.err / n.value) + " & " + num(T.err / T.value) + " & " +
         plateau_text(m.meta, "n") + " & " + plateau_text(m.meta, "T") + " & " +
         num(c.paper_cpu / 3600) + "\\\\\n";
}

// One row of the dilute-density table: scene & measured & 1/(L/d-(N-1)) & sigmas & 1/(L/d-N) &
// sigmas.
std::string dilute_row(const std::string& stem, const MdResult& m) {
  const Estimate n = window_mean(m.x, m.n, m.n_err, dilute_window(m.sys));
  const double K = commuter_density(m.sys), Cc = commuter_centre_density(m.sys);
  return "\\texttt{" + latex_text(stem) + "} & $" + latex_pm(n.value, n.err) + "$ & $" +
         latex_number(K, 5) + "$ & $" + latex_number((n.value - K) / n.err, 2) + "$ & $" +
         latex_number(Cc, 5) + "$ & $" + latex_number((n.value - Cc) / n.err, 2) + "$\\\\\n";
}

void model_numbers(LatexNumbers& out, const std::string& stem, const ModelData& m) {
  out.number(stem, "C", meta_number(m.meta, "C"), 4);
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
    out.number(stem, "Cerr", meta_number(f, "C_err"), 2);
    out.number(stem, "Cerrscaled", meta_number(f, "C_err_scaled"), 2);
    out.number(stem, "chired", meta_number(f, "chi2_reduced"), 2);
    // The error of C from the scatter of the residuals themselves (C_err sqrt(χ²_red), whatever
    // the weights; for the uniform fit the weights σ = 1 carry no information about the scatter).
    out.number(stem, "Cerrres", meta_number(f, "C_err") * std::sqrt(meta_number(f, "chi2_reduced")),
               2);
    out.set(stem, "fitweights", f.value("weights", std::string("?")));
  }
}

void hydro_bench_numbers(LatexNumbers& out, const nlohmann::json& j) {
  const std::string st = "hwp";
  out.number(st, "exactcpu", meta_number(j.at("exact"), "cpu_seconds"), 2);
  out.number(st, "exactpoints", meta_number(j.at("exact"), "points"), 3);
  out.number(st, "C", meta_number(j.at("problem"), "C"), 3);
  out.set(st, "N", std::to_string(j.at("problem").value("N", 0)));
  out.number(st, "e", meta_number(j.at("problem"), "e"), 6);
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
  out.number(st, "rtolloose", meta_number(loose, "rtol"), 1);
  out.number(st, "rtoltight", meta_number(tight, "rtol"), 1);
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

// Least-squares slope of log(error) against log(CPU seconds).
double loglog_slope(const std::vector<double>& x, const std::vector<double>& y) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int k = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!(x[i] > 0 && y[i] > 0)) continue;
    const double lx = std::log(x[i]), ly = std::log(y[i]);
    sx += lx, sy += ly, sxx += lx * lx, sxy += lx * ly, ++k;
  }
  return k < 2 ? NAN : (k * sxy - sx * sy) / (k * sxx - sx * sx);
}

void md_bench_numbers(LatexNumbers& out, const nlohmann::json& j) {
  const std::string st = "mdwp";
  const auto& meta = j.at("meta");
  out.set(st, "N", std::to_string(meta.value("N", 0)));
  out.number(st, "e", meta_number(meta, "e"), 6);
  out.number(st, "reft", meta_number(meta, "reference_t0"), 2);
  out.number(st, "refcpu", meta_number(meta, "reference_cpu_seconds"), 2);
  out.number(st, "referr", meta_number(meta, "reference_error_n"), 2);
  out.number(st, "referrdil", meta_number(meta, "reference_error_n_dilute"), 2);
  out.set(st, "dilutebins", std::to_string(meta.value("dilute_bins", 0)));
  out.number(st, "transient", meta_number(meta, "transient_t0"), 3);
  const char* qs[] = {"error_n", "error_T", "error_n_dilute", "error_T_dilute"};
  const char* qk[] = {"n", "T", "ndil", "Tdil"};
  struct Series {
    std::vector<double> dur, cpu, err[4];
  } ser[2];  // 0: exact averages, 1: snapshots
  for (const auto& r : j.at("series")) {
    Series& s = ser[r.value("snapshot_every_t0", 0.0) > 0 ? 1 : 0];
    s.dur.push_back(meta_number(r, "duration_t0"));
    s.cpu.push_back(meta_number(r, "cpu_seconds"));
    for (int q = 0; q < 4; ++q) s.err[q].push_back(meta_number(r, qs[q]));
  }
  const char* pk[] = {"ex", "sn"};
  for (int p = 0; p < 2; ++p) {
    const Series& s = ser[p];
    if (s.dur.empty()) continue;
    const std::size_t a = 0, b = s.dur.size() - 1;
    out.number(st, std::string(pk[p]) + "durfirst", s.dur[a], 2);
    out.number(st, std::string(pk[p]) + "durlast", s.dur[b], 2);
    out.number(st, std::string(pk[p]) + "cpufirst", s.cpu[a], 2);
    out.number(st, std::string(pk[p]) + "cpulast", s.cpu[b], 2);
    for (int q = 0; q < 4; ++q) {
      out.number(st, std::string(pk[p]) + qk[q] + "first", s.err[q][a], 2);
      out.number(st, std::string(pk[p]) + qk[q] + "last", s.err[q][b], 2);
      out.number(st, std::string(pk[p]) + qk[q] + "slope", loglog_slope(s.cpu, s.err[q]), 2);
      // The same duration, the paper's protocol against ours: error ratio (first and last).
    }
  }
  if (ser[0].dur.size() == ser[1].dur.size() && !ser[0].dur.empty()) {
    const std::size_t b = ser[0].dur.size() - 1;
    for (int q = 0; q < 4; ++q) {
      out.number(st, std::string("ratio") + qk[q] + "first", ser[1].err[q][0] / ser[0].err[q][0],
                 2);
      out.number(st, std::string("ratio") + qk[q] + "last", ser[1].err[q][b] / ser[0].err[q][b], 2);
    }
    out.number(st, "cpuratiolast", ser[1].cpu[b] / ser[0].cpu[b], 2);
    // The CPU time the paper's protocol needs to reach the error our shortest run has (log-log
    // interpolation along its series; n/a if it never does), and its ratio to that run's.
    for (int q = 0; q < 4; ++q) {
      const double target = ser[0].err[q][0];
      double cpu = NAN;
      const Series& sn = ser[1];
      for (std::size_t i = 0; i < sn.dur.size(); ++i) {
        if (sn.err[q][i] > target) continue;
        if (i == 0) {
          cpu = sn.cpu[0];
        } else {
          const double f =
              std::log(sn.err[q][i - 1] / target) / std::log(sn.err[q][i - 1] / sn.err[q][i]);
          cpu = std::exp(std::log(sn.cpu[i - 1]) + f * std::log(sn.cpu[i] / sn.cpu[i - 1]));
        }
        break;
      }
      out.number(st, std::string("match") + qk[q] + "cpu", cpu, 2);
      out.number(st, std::string("match") + qk[q] + "ratio", cpu / ser[0].cpu[0], 2);
    }
  }
}

std::vector<std::string> stems_of(const nlohmann::json& plan, const char* field) {
  std::set<std::string> s;
  for (const auto& c : plan.at("checks")) {
    if (c.contains(field) && c.at(field).is_string()) s.insert(c.at(field).get<std::string>());
    if (c.contains(field) && c.at(field).is_array())
      for (const auto& v : c.at(field)) s.insert(v.get<std::string>());
  }
  return {s.begin(), s.end()};
}

}  // namespace

ReportNumbers collect_report_numbers(const nlohmann::json& plan, const DataLocation& where,
                                     const std::vector<std::string>& width_scenes,
                                     const std::vector<int>& replicas) {
  ReportNumbers r;
  double md_wall = 0, md_cpu = 0, scene_cpu = 0, paper_cpu = 0;
  std::string cost_table, dilute_table;
  std::map<std::string, Estimate> dilute_n;
  int scenes = 0, fitsC = 0, fitsK = 0;
  // The x_CM trace scenes (read by the x-cm-bound checks) average a fixed window at every fidelity.
  std::set<std::string> trace_stems;
  for (const auto& c : plan.at("checks"))
    if (c.value("kind", "") == "x-cm-bound" && c.contains("md"))
      trace_stems.insert(c.at("md").get<std::string>());
  for (const auto& stem : stems_of(plan, "md")) {
    const MdResult m = load_md(where.path(stem));
    md_numbers(r.numbers, stem, m);
    md_wall += meta_number(m.meta, "wall_seconds");
    md_cpu += meta_number(m.meta, "cpu_seconds");
    scene_cpu += meta_number(m.meta, "cpu_seconds");
    cost_table += cost_row(stem, m);
    dilute_table += dilute_row(stem, m);
    const Estimate dn = window_mean(m.x, m.n, m.n_err, dilute_window(m.sys));
    dilute_n[stem] = dn;
    ++scenes;
    fitsC += std::abs(dn.value - commuter_centre_density(m.sys)) <= 3 * dn.err;
    fitsK += std::abs(dn.value - commuter_density(m.sys)) <= 3 * dn.err;
    const MdCost c = md_cost(m);
    if (!trace_stems.count(stem)) paper_cpu += c.paper_cpu;  // the traces show a fixed window
    r.numbers.number(stem, "paperhours", c.paper_cpu / 3600, 2);
    r.numbers.number(stem, "pert0", c.per_t0, 3);
  }
  r.numbers.set("cost", "table", cost_table);
  r.numbers.set("dilute", "table", dilute_table);
  r.numbers.set("dilute", "scenes", std::to_string(scenes));
  r.numbers.set("dilute", "fitsC", std::to_string(fitsC));
  r.numbers.set("dilute", "fitsK", std::to_string(fitsK));
  r.numbers.number("cost", "scenecpu", scene_cpu, 3);
  r.numbers.number("cost", "paperhours", paper_cpu / 3600, 2);
  r.numbers.number("cost", "paperT", kPaperT0, 2);
  std::vector<std::string> models = stems_of(plan, "model");
  for (const char* f : {"other", "models"})
    for (const auto& s : stems_of(plan, f)) models.push_back(s);
  for (const auto& s : plan.value("report_models", nlohmann::json::array()))
    models.push_back(s.get<std::string>());
  for (const auto& stem : models) {
    const ModelData mo = load_model(where.path(stem));
    model_numbers(r.numbers, stem, mo);
    // The model's ñ(0) against the MD dilute density of the scene it was fitted to or run for.
    const auto dash = stem.find("-hydro");
    const std::string scene =
        dash == std::string::npos ? stem.substr(0, stem.find("-ideal")) : stem.substr(0, dash);
    const auto it = dilute_n.find(scene);
    const double n0 = meta_number(mo.meta, "n0");
    if (it != dilute_n.end() && std::isfinite(n0)) {
      r.numbers.number(stem, "nzeroratio", n0 / it->second.value, 3);
      r.numbers.number(stem, "nzerosig", (n0 - it->second.value) / it->second.err, 2);
      r.numbers.set(stem, "nzerowhere", n0 > it->second.value ? "above" : "below");
    }
  }

  for (const auto& scene : width_scenes) {
    std::vector<double> spreads;
    MdResult first = load_md(where.path(scene));
    spreads.push_back(md_spread(first).value);
    for (int k : replicas) {
      const MdResult m = load_md(where.path(scene + "-r" + std::to_string(k)));
      spreads.push_back(md_spread(m).value);
      md_wall += meta_number(m.meta, "wall_seconds");
      md_cpu += meta_number(m.meta, "cpu_seconds");
    }
    const Estimate S = replica_mean(spreads);
    const ModelData h = load_model(where.path(scene + "-hydro"));
    r.widths.push_back(
        {first.sys.e, S.value, S.err, model_spread(h), static_cast<int>(spreads.size())});
    r.numbers.pm(scene, "width", S.value, S.err);
    r.numbers.set(scene, "widthreps", std::to_string(spreads.size()));
    r.numbers.number(scene, "widthhydro", model_spread(h), 3);
  }
  r.numbers.number("all", "mdwall", md_wall, 3);
  r.numbers.number("all", "mdcpu", md_cpu, 3);

  // The benchmarks the report discusses: "benchmarks": {"hydro": STEM, "md": STEM}.
  if (plan.contains("benchmarks")) {
    const auto& b = plan.at("benchmarks");
    if (b.contains("hydro"))
      hydro_bench_numbers(r.numbers, read_json_file(where.path(b.at("hydro").get<std::string>()),
                                                    "benchmark result"));
    if (b.contains("md"))
      md_bench_numbers(
          r.numbers, read_json_file(where.path(b.at("md").get<std::string>()), "benchmark result"));
  }

  const auto checks = run_plan(plan, where);
  int passed = 0;
  std::string table;
  for (const auto& c : checks) {
    passed += c.passed;
    table += latex_text(c.figure) + " & " + latex_text(c.quantity) + " & $" +
             latex_number(c.value, 5) + "$ & $" + latex_number(c.expected, 5) + "$ & $" +
             latex_number(c.tolerance, 2) + "$ & " + (c.passed ? "pass" : "\\textbf{FAIL}") +
             "\\\\\n";
  }
  r.numbers.set("checks", "passed", std::to_string(passed));
  r.numbers.set("checks", "failed", std::to_string(checks.size() - passed));
  r.numbers.set("checks", "table", table);
  return r;
}

std::string width_table(const std::vector<WidthRow>& rows) {
  std::string t =
      "# e S_md S_md_err S_hydro replicas (S: rods left of the close-packed boundary)\n";
  char b[160];
  for (const auto& w : rows) {
    std::snprintf(b, sizeof b, "%.8g %.8g %.8g %.8g %d\n", w.e, w.md, w.md_err, w.hydro,
                  w.replicas);
    t += b;
  }
  return t;
}

}  // namespace knudsen::pipeline
