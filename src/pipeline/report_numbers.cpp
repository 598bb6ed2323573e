#include "pipeline/report_numbers.h"

#include <cmath>
#include <cstdio>
#include <set>

#include "pipeline/measures.h"
#include "pipeline/run_data.h"

namespace knudsen::pipeline {
namespace {

double meta_number(const nlohmann::json& meta, const char* key) {
  return meta.contains(key) && meta.at(key).is_number() ? meta.at(key).get<double>() : NAN;
}

void md_numbers(LatexNumbers& out, const std::string& stem, const MdData& m) {
  const System& s = m.sys;
  out.set(stem, "N", std::to_string(s.N));
  out.number(stem, "e", s.e, 6);
  out.number(stem, "eps", 1 - s.e * s.e, 3);
  out.number(stem, "Neps", s.N * (1 - s.e * s.e), 2);
  out.number(stem, "duration", meta_number(m.meta, "averaged_time_t0"), 3);
  out.number(stem, "transient", value_at(m.meta, "/params/transient", m.path).get<double>(), 3);
  out.number(stem, "wall", meta_number(m.meta, "wall_seconds"), 3);
  out.number(stem, "collisions", meta_number(m.meta, "collisions_total"), 3);
  out.number(stem, "rate", meta_number(m.meta, "collisions_per_second"), 2);
  out.number(stem, "xone", s.x1_packed(), 4);
  const Window w = dilute_window(s);
  out.number(stem, "winhi", w.hi, 3);
  const Estimate n = window_mean(m.x, m.n, m.n_err, w);
  out.pm(stem, "ndil", n.value, n.err);
  out.number(stem, "ndilK", commuter_density(s), 6);
  out.number(stem, "ndilC", commuter_centre_density(s), 6);
  out.number(stem, "ndilCsig", (n.value - commuter_centre_density(s)) / n.err, 2);
  const Estimate T = window_mean(m.x, m.T, m.T_err, w);
  out.pm(stem, "Tdil", T.value, T.err);
  out.number(stem, "Tfn", footnote27_temperature(s), 4);
  out.number(stem, "Tlin", 1 - (s.N - 1) * (1 - s.e), 4);
  out.number(stem, "Tfnsig", (T.value - footnote27_temperature(s)) / T.err, 2);
  const Estimate S = md_spread(m);
  out.pm(stem, "spread", S.value, S.err);
  out.number(stem, "Eargmax", argmax_position(m.x, m.E), 4);
  if (!m.trace_x_cm.empty()) {
    out.number(stem, "xcmmax", max_x_cm(m), 6);
    out.number(stem, "xcmbound", x_cm_bound(s), 6);
  }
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
  if (m.meta.contains("fit") && m.meta.at("fit").is_object())
    out.number(stem, "fitrms", m.meta.at("fit").value("rms_residual", NAN), 2);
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
                                     const std::vector<std::string>& width_scenes, const std::vector<int>& replicas) {
  ReportNumbers r;
  double md_wall = 0;
  for (const auto& stem : stems_of(plan, "md")) {
    const MdData m = load_md(where.path(stem));
    md_numbers(r.numbers, stem, m);
    md_wall += meta_number(m.meta, "wall_seconds");
  }
  std::vector<std::string> models = stems_of(plan, "model");
  for (const char* f : {"other", "models"})
    for (const auto& s : stems_of(plan, f)) models.push_back(s);
  for (const auto& s : plan.value("report_models", nlohmann::json::array())) models.push_back(s.get<std::string>());
  for (const auto& stem : models) model_numbers(r.numbers, stem, load_model(where.path(stem)));

  for (const auto& scene : width_scenes) {
    std::vector<double> spreads;
    MdData first = load_md(where.path(scene));
    spreads.push_back(md_spread(first).value);
    for (int k : replicas) {
      const MdData m = load_md(where.path(scene + "-r" + std::to_string(k)));
      spreads.push_back(md_spread(m).value);
      md_wall += meta_number(m.meta, "wall_seconds");
    }
    const Estimate S = replica_mean(spreads);
    const ModelData h = load_model(where.path(scene + "-hydro"));
    r.widths.push_back({first.sys.e, S.value, S.err, model_spread(h), static_cast<int>(spreads.size())});
    r.numbers.pm(scene, "width", S.value, S.err);
    r.numbers.set(scene, "widthreps", std::to_string(spreads.size()));
    r.numbers.number(scene, "widthhydro", model_spread(h), 3);
  }
  r.numbers.number("all", "mdwall", md_wall, 3);

  const auto checks = run_plan(plan, where);
  int passed = 0;
  std::string table;
  for (const auto& c : checks) {
    passed += c.passed;
    table += latex_text(c.figure) + " & " + latex_text(c.quantity) + " & $" + latex_number(c.value, 5) + "$ & $" + latex_number(c.expected, 5) +
             "$ & $" + latex_number(c.tolerance, 2) + "$ & " + (c.passed ? "pass" : "\\textbf{FAIL}") + "\\\\\n";
  }
  r.numbers.set("checks", "passed", std::to_string(passed));
  r.numbers.set("checks", "failed", std::to_string(checks.size() - passed));
  r.numbers.set("checks", "table", table);
  return r;
}

std::string width_table(const std::vector<WidthRow>& rows) {
  std::string t = "# e S_md S_md_err S_hydro replicas (S: rods left of the close-packed boundary)\n";
  char b[160];
  for (const auto& w : rows) {
    std::snprintf(b, sizeof b, "%.8g %.8g %.8g %.8g %d\n", w.e, w.md, w.md_err, w.hydro, w.replicas);
    t += b;
  }
  return t;
}

}  // namespace knudsen::pipeline
