#include "report/figure_numbers.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "analysis/measures.h"
#include "analysis/run_data.h"
#include "common/error.h"
#include "common/json_file.h"
#include "runs/two_rods.h"

namespace knudsen::report {

using namespace analysis;
namespace {

std::string named_stem(const nlohmann::json& plan, const char* section, const char* key) {
  if (!plan.contains(section) || !plan.at(section).contains(key) ||
      !plan.at(section).at(key).is_string())
    throw UsageError(std::string("check plan needs \"") + section + "\".\"" + key +
                     "\", a data stem");
  return plan.at(section).at(key).get<std::string>();
}

void scene_caption_numbers(LatexNumbers& out, const std::string& stem, const MdResult& m) {
  out.number(stem, "L", m.sys.L_over_d(), 4);
  out.exact(stem, "durrep", m.meta.value("averaged_time_per_replica_t0", NAN), 3);
  const auto& p = m.meta.at("params");
  if (p.contains("trace-every") && p.at("trace-every").is_number())
    out.number(stem, "traceevery", p.at("trace-every").get<double>(), 2);
}

// One column of the table of C fits: C with the standard error from the scatter of the
// residuals, the rms residual, and where the model's and the MD's densities reach one half.
struct CFit {
  std::string stem;
  int N = 0;
  double C = 0, C_err = 0, rms = 0, xhalf_model = 0, xhalf_md = 0;
  bool C_converged = false;
};

CFit c_fit(const std::string& stem, const DataLocation& where) {
  const ModelData h = load_model(where.path(stem));
  const auto& f = value_at(h.meta, "/fit", h.path);
  const MdResult md = load_md(value_at(h.meta, "/params/fit", h.path).get<std::string>());
  CFit c;
  c.stem = stem;
  c.N = h.sys.N;
  const Estimate C = fitted_C(h);
  c.C = C.value;
  c.C_err = C.err;
  c.C_converged = C.converged;
  c.rms = f.value("rms_residual", NAN);
  c.xhalf_model = first_reaching(h.x, h.n, 0.5).value_or(NAN);
  c.xhalf_md = first_reaching(md.x, md.n, 0.5).value_or(NAN);
  return c;
}

}  // namespace

void figure_numbers(LatexNumbers& out, const nlohmann::json& plan, const DataLocation& where) {
  std::set<std::string> md;
  for (const auto& c : plan.at("checks"))
    if (c.contains("md") && c.at("md").is_string()) md.insert(c.at("md").get<std::string>());
  for (const auto& stem : md) scene_caption_numbers(out, stem, load_md(where.path(stem)));
  // The tube of each benchmark's problem.
  if (plan.contains("benchmarks")) {
    const auto& b = plan.at("benchmarks");
    if (b.contains("hydro")) {
      const std::string f = where.path(b.at("hydro").get<std::string>());
      out.number(
          "hwp", "L",
          value_at(read_json_file(f, "benchmark result"), "/problem/L_over_d", f).get<double>(), 4);
    }
    if (b.contains("md")) {
      const std::string f = where.path(b.at("md").get<std::string>());
      const nlohmann::json j = read_json_file(f, "benchmark result");
      out.number("mdwp", "L",
                 value_at(j, "/meta/L", f).get<double>() / value_at(j, "/meta/d", f).get<double>(),
                 4);
    }
  }
  // The shooting solutions' tolerance.
  for (const auto& c : plan.at("checks"))
    if (c.value("kind", "") == "shooting-vs-exact" && c.contains("other")) {
      const std::string stem = c.at("other").get<std::string>();
      const ModelData sh = load_model(where.path(stem));
      out.exact(stem, "rtol", value_at(sh.meta, "/params/rtol", sh.path).get<double>());
    }

  // Fig. 1(a, b).
  const std::string cs = named_stem(plan, "figures", "configurations");
  const nlohmann::json cj = read_json_file(where.path(cs), "md result");
  const MdResult cm = load_md(where.path(cs));
  scene_caption_numbers(out, cs, cm);
  out.set(cs, "N", std::to_string(cm.sys.N));
  out.exact(cs, "e", cm.sys.e);
  out.set(cs, "seed", std::to_string(cm.meta.at("params").value("seed", 0LL)));
  const auto& snaps = value_at(cj, "/snapshots", cm.path);
  if (snaps.size() < 2) throw UsageError(cm.path + ": Fig. 1(a, b) needs two snapshots");
  const char* tag[] = {"a", "b"};
  for (int k = 0; k < 2; ++k) {
    const auto x = snaps.at(k).at("x").get<std::vector<double>>();
    const auto v = snaps.at(k).at("v").get<std::vector<double>>();
    const std::string p = tag[k];
    const double t = snaps.at(k).at("t").get<double>();
    out.number(cs, "t" + p, t, 3);
    // "t = 0", a start with no unit; "t = 1e4 t0" otherwise.
    out.set(cs, "when" + p, t == 0 ? "$t=0$" : "$t=" + latex_number(t, 3) + "\\,t_0$");
    out.number(cs, "commuter" + p, x.front() / cm.sys.d, 3);
    out.number(cs, "commuterv" + p, v.front() / std::sqrt(cm.sys.T0), 2);
    // The length the cluster occupies at the right wall, against (N - 1) d close packed.
    out.number(cs, "reach" + p, (cm.sys.L - (x.at(1) - 0.5 * cm.sys.d)) / cm.sys.d, 3);
    double vmax = 0;
    for (std::size_t i = 1; i < v.size(); ++i) vmax = std::max(vmax, std::abs(v[i]));
    out.number(cs, "clusterv" + p, vmax / std::sqrt(cm.sys.T0), 2);
  }

  // Fig. 2.
  const std::string ks = named_stem(plan, "figures", "collision");
  const nlohmann::json kj = read_json_file(where.path(ks), "collision result");
  const auto w = runs::worldlines_from_json(kj, where.path(ks));
  const auto mc = runs::measure_collision(w);
  out.exact(ks, "e", value_at(kj, "/meta/params/e", ks).get<double>());
  out.number(ks, "vone", mc.v1, 4);
  out.number(ks, "vtwo", mc.v2, 4);
  out.number(ks, "vonep", mc.v1_after, 4);
  out.number(ks, "vtwop", mc.v2_after, 4);
  out.number(ks, "sum", mc.v1 + mc.v2, 4);
  out.number(ks, "sump", mc.v1_after + mc.v2_after, 4);
  out.number(ks, "sumdiff", std::abs(mc.v1_after + mc.v2_after - mc.v1 - mc.v2), 2);
  out.number(ks, "restitution", -(mc.v2_after - mc.v1_after) / (mc.v2 - mc.v1), 6);
  out.number(ks, "tcontact", w.t_contact, 3);

  // The fits of C on each scene alone, one column each.
  std::vector<CFit> fits;
  const auto& cl = plan.contains("claims") ? plan.at("claims") : nlohmann::json::object();
  if (!cl.contains("C") || !cl.at("C").is_array())
    throw UsageError("check plan needs \"claims\".\"C\": the stems of the fits of C");
  for (const auto& s : cl.at("C")) fits.push_back(c_fit(s.get<std::string>(), where));
  std::string head = "fitted on", rows[5] = {"$N$", "$C$", "rms residual in $\\tilde n$",
                                             "model $\\tilde x_{1/2}$", "MD $\\tilde x_{1/2}$"};
  for (const auto& f : fits) {
    head += " & \\texttt{" + latex_text(f.stem) + "}";
    rows[0] += " & " + std::to_string(f.N);
    rows[1] += " & $" + latex_pm(f.C, f.C_err) + "$" + (f.C_converged ? "" : "\\,(n.c.)");
    rows[2] += " & $" + latex_number(f.rms, 2) + "$";
    rows[3] += " & $" + latex_number(f.xhalf_model, 4) + "$";
    rows[4] += " & $" + latex_number(f.xhalf_md, 4) + "$";
  }
  // The whole tabular: its column count follows the plan.
  std::string table = "\\begin{tabular}{l" + std::string(fits.size(), 'c') + "}\\toprule\n" + head +
                      "\\\\\n\\midrule\n";
  for (const auto& r : rows) table += r + "\\\\\n";
  out.set("cfits", "table", table + "\\bottomrule\n\\end{tabular}");
  if (fits.size() >= 2) out.number("cfits", "ratio", fits[1].C / fits[0].C, 3);
}

}  // namespace knudsen::report
