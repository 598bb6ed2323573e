#include "analysis/checks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>
#include <utility>

#include "analysis/measures.h"
#include "analysis/run_data.h"
#include "analysis/tolerances.h"
#include "common/error.h"
#include "common/json_file.h"
#include "runs/gas_statistics.h"
#include "runs/two_rods.h"

namespace knudsen::analysis {
namespace {

constexpr double kSigmas = 3.0;  // tolerance in units of the data's own standard error

std::string field(const nlohmann::json& entry, const char* name) {
  if (!entry.contains(name) || !entry.at(name).is_string())
    throw UsageError("check plan entry " + entry.dump() + " needs a string \"" + name + "\"");
  return entry.at(name).get<std::string>();
}

// How a check compares its value with what is expected, within its tolerance, and the words
// its line says it in. Only `within` refuses a value that is not finite outright.
struct Relation {
  const char* text;
  bool (*holds)(double value, double expected, double tol);
};
constexpr Relation kWithin{"|value - expected| <= tolerance", [](double v, double e, double t) {
                             return std::isfinite(v) && std::abs(v - e) <= t;
                           }};
constexpr Relation kExceeds{"value > expected + tolerance",
                            [](double v, double e, double t) { return v > e + t; }};
constexpr Relation kAtMost{"value <= expected + tolerance",
                           [](double v, double e, double t) { return v <= e + t; }};
constexpr Relation kAtLeast{"value >= expected - tolerance",
                            [](double v, double e, double t) { return v >= e - t; }};

CheckResult compare(const Relation& rel, const Label& quantity, const std::string& file,
                    double value, double expected, double tol) {
  CheckResult r;
  r.quantity = quantity.text;
  r.quantity_name = quantity.name;
  r.file = file;
  r.value = value;
  r.expected = expected;
  r.tolerance = tol;
  r.passed = rel.holds(value, expected, tol);
  r.relation = rel.text;
  return r;
}

CheckResult within(const Label& quantity, const std::string& file, double value, double expected,
                   double tol) {
  return compare(kWithin, quantity, file, value, expected, tol);
}

// The trapezoid rule's error, bounded by the difference between the rule on every sample and on
// every other sample (no Richardson factor: near the cluster the integrand is not smooth).
double quadrature_error(const ModelData& m) {
  ModelData half = m;
  half.x.clear();
  half.n.clear();
  for (std::size_t i = 0; i < m.x.size(); i += 2) {
    half.x.push_back(m.x[i]);
    half.n.push_back(m.n[i]);
  }
  if (half.x.back() != m.x.back()) {
    half.x.push_back(m.x.back());
    half.n.push_back(m.n.back());
  }
  return std::abs(model_mass(m) - model_mass(half));
}

using Runner = std::function<std::vector<CheckResult>(const nlohmann::json&, const DataLocation&)>;

std::vector<CheckResult> md_mass_check(const nlohmann::json& c, const DataLocation& w) {
  const MdResult m = load_md(w.path(field(c, "md")));
  // Every batch holds exactly N rods, so the sum has no statistical error, only round-off.
  return {within({"mass integral of n over x", Quantity::Mass}, m.path, md_mass(m).value, m.sys.N,
                 1e-9 * m.sys.N)};
}

std::vector<CheckResult> model_mass_check(const nlohmann::json& c, const DataLocation& w) {
  const ModelData m = load_model(w.path(field(c, "model")));
  return {within({"mass integral of n over x", Quantity::Mass}, m.path, model_mass(m), m.sys.N,
                 kSigmas * quadrature_error(m) + 1e-9 * m.sys.N)};
}

// The md run's transient against what its scene's measured relaxation asks for (runs/relaxation.h:
// kTransientTaus times the slowest observable's tau), from the relaxation run of the same start
// (data <md stem>-relaxation-<init>). A relaxation not resolved within its own run cannot say.
std::vector<CheckResult> transient_check(const nlohmann::json& c, const DataLocation& w) {
  const MdResult m = load_md(w.path(field(c, "md")));
  const auto& params = m.meta.at("params");
  const std::string init = params.value("init", std::string("cluster"));
  const std::string file = w.path(field(c, "md") + "-relaxation-" + init);
  const nlohmann::json r = read_json_file(file, "relaxation result");
  const auto& needed = r.at("transient_needed_t0");
  const std::string slowest = r.value("slowest", std::string("?"));
  CheckResult out = compare(kAtLeast,
                            {"transient (t0) against the relaxation from the " + init +
                                 " start (slowest: " + slowest + ")",
                             Quantity::Transient},
                            m.path, params.value("transient", NAN),
                            needed.is_number() ? needed.get<double>() : INFINITY, 0.0);
  out.start = init;
  out.slowest = slowest;
  if (!needed.is_number() || !std::isfinite(needed.get<double>())) {
    out.converged = false;
    out.why = file + ": the " + r.value("slowest", std::string("?")) +
              " relaxation is not resolved within the relaxation run (make it longer)";
  }
  return {out};
}

// A check on a quantity whose error is not established says so instead of passing or failing.
CheckResult judged(CheckResult r, const Estimate& e) {
  r.converged = e.converged;
  r.why = e.why;
  return r;
}

// A quantity against the band the paper allows it (tolerances.h), the one its claim reads: it
// passes when its 3-sigma range meets the band, so that a check never passes what the claim
// finds to disagree, nor fails what the claim confirms.
CheckResult band_check(const Label& quantity, const std::string& file, const Estimate& e,
                       const Band& b) {
  return judged(
      within(quantity, file, e.value, 0.5 * (b.lo + b.hi), 0.5 * (b.hi - b.lo) + kSigmas * e.err),
      e);
}

// The mean density of the md data's dilute window (its summary dilute_n) against `expected`, by
// `rel`, within 3 of its errors and `slack` more.
std::vector<CheckResult> dilute_density_against(const nlohmann::json& c, const DataLocation& w,
                                                const Relation& rel, const Label& quantity,
                                                double (*expected)(const System&),
                                                double (*slack)(const System&)) {
  const MdResult m = load_md(w.path(field(c, "md")));
  const Estimate n = md_summary(m, "dilute_n");
  return {judged(
      compare(rel, quantity, m.path, n.value, expected(m.sys), kSigmas * n.err + slack(m.sys)), n)};
}

double no_slack(const System&) {
  return 0.0;
}

// Eq. (17) at the model's resolution: one rod over a free length that ends in the boundary
// region (tolerances.h, the band of the claim).
std::vector<CheckResult> dilute_density_check(const nlohmann::json& c, const DataLocation& w) {
  const MdResult m = load_md(w.path(field(c, "md")));
  return {band_check({"dilute density n against Eq. (17) at the boundary region's resolution",
                      Quantity::Eq17Density},
                     m.path, md_summary(m, "dilute_n"), eq17_band(boundary_region(m)))};
}

// The sharper statement the data support (see the report): one rod whose centre ranges over
// L/d - N, within the error bar alone. It holds while the cluster stays packed; a small cluster
// that expands now and then (N = 20, Fig. 3(a)) puts more than the commuter in the dilute region
// (dilute-density-lower-bound).
std::vector<CheckResult> dilute_centre_density_check(const nlohmann::json& c,
                                                     const DataLocation& w) {
  return dilute_density_against(c, w, kWithin,
                                {"dilute density n against 1/(L/d - N)", Quantity::CentreDensity},
                                commuter_centre_density, no_slack);
}

// For a cluster that expands now and then, only a bound: an expansion shortens the commuter's
// range and can let a second rod into the dilute region, and both raise the density there.
std::vector<CheckResult> dilute_density_lower_bound_check(const nlohmann::json& c,
                                                          const DataLocation& w) {
  return dilute_density_against(
      c, w, kAtLeast, {"dilute density n at least 1/(L/d - N)", Quantity::CentreDensityBound},
      commuter_centre_density, no_slack);
}

// The finding the dilute density gives in the one-commuter state (runs/gas_statistics.h): one
// rod over the range of its centre, 1/(L/d - N), within 3 of its errors. An exact value against
// a converged error: a statistical check that fails when the data or the estimator change.
std::vector<CheckResult> one_commuter_density_check(const nlohmann::json& c,
                                                    const DataLocation& w) {
  const MdResult m = load_md(w.path(field(c, "md")));
  const auto records = runs::read_md_result(m.path, runs::MdContent::Records).records;
  const runs::Summary n = runs::one_commuter(records, m.sys, m.bin * m.sys.d).n;
  const Estimate e{n.value, n.error, n.converged, n.reason()};
  return {
      judged(within({"dilute density n at k = 1 against 1/(L/d - N)", Quantity::OneCommuterDensity},
                    m.path, e.value, commuter_centre_density(m.sys), kSigmas * e.err),
             e)};
}

std::vector<CheckResult> dilute_temperature_check(const nlohmann::json& c, const DataLocation& w) {
  const MdResult m = load_md(w.path(field(c, "md")));
  return {band_check({"dilute temperature T against footnote 27", Quantity::PlateauT}, m.path,
                     md_summary(m, "plateau_T"), footnote27_band(m.sys))};
}

std::vector<CheckResult> exchange_checks(const nlohmann::json& c, const DataLocation& w) {
  const MdResult m = load_md(w.path(field(c, "md")));
  std::vector<CheckResult> out;
  const Estimate dil = window_largest_magnitude(m.x, m.E, m.E_err, dilute_window(m.sys));
  out.push_back(compare(kAtMost,
                        {"largest |E_exch| in the dilute region", Quantity::ExchangeDilute}, m.path,
                        dil.value, 0.0, kSigmas * dil.err));

  // The maximum sits at the cluster's edge: the run's summary exch_peak_x against the band of
  // its claim (tolerances.h), relative to x1.
  Estimate peak = md_summary(m, "exch_peak_x");
  peak.value -= m.sys.x1_packed();
  out.push_back(band_check({"position of the largest E_exch minus x1, against the boundary region",
                            Quantity::ExchangePeak},
                           m.path, peak, edge_band(m.sys, boundary_region(m))));

  // At the insulating wall the exchange has fallen well below its maximum.
  const std::size_t imax =
      static_cast<std::size_t>(std::max_element(m.E.begin(), m.E.end()) - m.E.begin());
  const std::size_t last = m.E.size() - 1;
  out.push_back(
      compare(kExceeds, {"largest E_exch minus E_exch at the right wall", Quantity::ExchangeWall},
              m.path, m.E[imax] - m.E[last], 0.0, kSigmas * (m.E_err[imax] + m.E_err[last])));
  return out;
}

std::vector<CheckResult> x_cm_check(const nlohmann::json& c, const DataLocation& w) {
  const MdResult m = load_md(w.path(field(c, "md")));
  if (m.trace_x_cm.empty()) throw UsageError(m.path + ": no x_CM trace");
  return {compare(kAtMost,
                  {"largest x_CM of the cluster against L/d - (N-1)/2", Quantity::XcmBound}, m.path,
                  max_x_cm(m), x_cm_bound(m.sys), 1e-9 * m.sys.L_over_d())};
}

std::vector<CheckResult> widening_check(const nlohmann::json& c, const DataLocation& w) {
  if (!c.contains("models") || !c.at("models").is_array() || c.at("models").size() < 2)
    throw UsageError("check plan entry " + c.dump() + " needs \"models\": at least two stems");
  std::vector<ModelData> ms;
  for (const auto& s : c.at("models")) ms.push_back(load_model(w.path(s.get<std::string>())));
  std::sort(ms.begin(), ms.end(),
            [](const ModelData& a, const ModelData& b) { return a.sys.e < b.sys.e; });
  std::vector<CheckResult> out;
  // A C at its fit's bound is no fit: the widths it gives compare nothing.
  for (const auto& m : ms)
    if (const std::string why = fit_at_bound(m); !why.empty()) {
      CheckResult r = compare(kWithin,
                              {"fit of C inside its bracket (before the hydro widening with e)",
                               Quantity::FitInBracket},
                              m.path, m.meta.value("C", NAN), NAN, 0.0);
      r.passed = false;
      r.relation = why;
      return {r};
    }
  // The width of the model's density rise (10-90 %, measures.h), the measure its claim reads;
  // a crossing interpolated between samples is off by less than the largest sample spacing in
  // the region, the tolerance.
  const auto width = [](const ModelData& m) {
    const Window r = rise_region(m.x, m.n, dilute_window(m.sys));
    double spacing = 0;
    for (std::size_t k = 1; k < m.x.size(); ++k)
      if (m.x[k] >= r.lo && m.x[k - 1] <= r.hi) spacing = std::max(spacing, m.x[k] - m.x[k - 1]);
    return std::pair<double, double>{r.hi - r.lo, spacing};
  };
  for (std::size_t i = 1; i < ms.size(); ++i) {
    char q[160];
    std::snprintf(q, sizeof q,
                  "hydro density rise width at e = %.6g minus at e = %.6g (widening as e -> 1)",
                  ms[i].sys.e, ms[i - 1].sys.e);
    const auto [wb, sb] = width(ms[i]);
    const auto [wa, sa] = width(ms[i - 1]);
    out.push_back(
        compare(kExceeds, {q, Quantity::RiseWidening}, ms[i].path, wb - wa, 0.0, sa + sb));
    out.back().e = ms[i].sys.e;
    out.back().e_before = ms[i - 1].sys.e;
  }
  return out;
}

std::vector<CheckResult> shooting_check(const nlohmann::json& c, const DataLocation& w) {
  const ModelData ex = load_model(w.path(field(c, "model")));
  const ModelData sh = load_model(w.path(field(c, "other")));
  const double rtol = value_at(sh.meta, "/params/rtol", sh.path).get<double>();
  double worst = 0;
  for (std::size_t i = 0; i < sh.x.size(); ++i)
    worst = std::max(worst, std::abs(sh.T[i] - interpolate(ex.x, ex.T, sh.x[i])));
  const double n0e = value_at(ex.meta, "/n0", ex.path).get<double>(),
               n0s = value_at(sh.meta, "/n0", sh.path).get<double>();
  // The shooting integrator's tolerance, amplified by the conditioning of the boundary-value
  // problem, bounds how far it may be from the closed form.
  const double tol = 1e4 * rtol;
  return {
      within({"shooting n(0) relative to the exact solution's", Quantity::ShootingN0}, sh.path,
             n0s / n0e, 1.0, tol),
      within({"shooting T(x) against the exact solution, largest difference", Quantity::ShootingT},
             sh.path, worst, 0.0, tol)};
}

// Fig. 2: the velocities read off the engine's worldlines obey the paper's rule, Eqs. (1)-(2):
// momentum conserved and the relative velocity reversed and scaled by e, to round-off (the
// slopes of positions of order L sampled a time step apart); the rods touch and never overlap.
std::vector<CheckResult> collision_rule_check(const nlohmann::json& c, const DataLocation& w) {
  const std::string path = w.path(field(c, "collision"));
  const nlohmann::json j = read_json_file(path, "collision result");
  const runs::MeasuredCollision m = runs::measure_collision(runs::worldlines_from_json(j, path));
  const double e = value_at(j, "/meta/params/e", path).get<double>();
  const double d = value_at(j, "/meta/params/d", path).get<double>();
  const double scale = std::abs(m.v1) + std::abs(m.v2), tol = 1e-9 * scale;
  return {within({"momentum v1' + v2' against v1 + v2", Quantity::Momentum}, path,
                 m.v1_after + m.v2_after, m.v1 + m.v2, tol),
          within({"relative velocity v2' - v1' against -e (v2 - v1)", Quantity::RelativeVelocity},
                 path, m.v2_after - m.v1_after, -e * (m.v2 - m.v1), tol),
          within({"closest approach of the centres against d", Quantity::ClosestApproach}, path,
                 m.closest, d, 1e-9 * d)};
}

const std::map<std::string, Runner>& runners() {
  static const std::map<std::string, Runner> r = {
      {"mass", md_mass_check},
      {"model-mass", model_mass_check},
      {"dilute-density", dilute_density_check},
      {"dilute-centre-density", dilute_centre_density_check},
      {"dilute-density-lower-bound", dilute_density_lower_bound_check},
      {"dilute-temperature", dilute_temperature_check},
      {"one-commuter-density", one_commuter_density_check},
      {"exchange", exchange_checks},
      {"x-cm-bound", x_cm_check},
      {"hydro-widening", widening_check},
      {"shooting-vs-exact", shooting_check},
      {"collision-rule", collision_rule_check},
      {"transient", transient_check},
  };
  return r;
}

}  // namespace

std::vector<std::string> check_kinds() {
  std::vector<std::string> k;
  for (const auto& [name, fn] : runners()) k.push_back(name);
  return k;
}

std::vector<CheckResult> run_check(const nlohmann::json& entry, const DataLocation& where) {
  const std::string kind = field(entry, "kind"), figure = field(entry, "figure");
  const auto it = runners().find(kind);
  if (it == runners().end()) {
    std::string known;
    for (const auto& k : check_kinds()) known += (known.empty() ? "" : ", ") + k;
    throw UsageError("check plan: unknown kind \"" + kind + "\" (known: " + known + ")");
  }
  std::vector<CheckResult> out = it->second(entry, where);
  for (auto& r : out) r.figure = figure;
  return out;
}

std::vector<CheckResult> run_plan(const nlohmann::json& plan, const DataLocation& where) {
  if (!plan.contains("checks") || !plan.at("checks").is_array())
    throw UsageError("check plan needs a \"checks\" array");
  std::vector<CheckResult> all;
  for (const auto& entry : plan.at("checks")) {
    try {
      for (auto& r : run_check(entry, where)) all.push_back(r);
    } catch (const UsageError& e) {
      // A plan mistake stops everything; unreadable data fails this entry only.
      const std::string what = e.what();
      if (what.rfind("check plan", 0) == 0) throw;
      CheckResult r;
      r.figure = entry.value("figure", "?");
      if (where.missing_allowed && dynamic_cast<const MissingFile*>(&e)) {
        r.quantity = entry.value("kind", "?");
        r.file = what;
        r.value = r.expected = r.tolerance = std::numeric_limits<double>::quiet_NaN();
        r.relation = "published";
        r.converged = false;
        r.published = false;
        all.push_back(r);
        continue;
      }
      r.quantity = "data (" + entry.value("kind", "?") + ")";
      r.file = what;
      r.value = r.expected = r.tolerance = std::numeric_limits<double>::quiet_NaN();
      r.relation = "readable";
      all.push_back(r);
    }
  }
  return all;
}

std::string describe(const CheckResult& r) {
  if (!r.published) return "NOT PUBLISHED " + r.figure + ": " + r.quantity + " [" + r.file + "]";
  char b[1024];
  std::snprintf(b, sizeof b, "%s %s: %s = %.10g, expected %.10g, tolerance %.3g (%s) [%s]%s%s",
                !r.published   ? "NOT PUBLISHED"
                : !r.converged ? "NOT CONVERGED"
                : r.passed     ? "PASS"
                               : "FAIL",
                r.figure.c_str(), r.quantity.c_str(), r.value, r.expected, r.tolerance,
                r.relation.c_str(), r.file.c_str(), r.converged ? "" : ": ", r.why.c_str());
  return b;
}

}  // namespace knudsen::analysis
