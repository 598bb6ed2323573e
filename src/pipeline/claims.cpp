#include "pipeline/claims.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>

#include "common/error.h"
#include "common/json_file.h"
#include "observers/blocking.h"
#include "pipeline/measures.h"
#include "pipeline/run_data.h"

namespace knudsen::pipeline {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string stem_at(const nlohmann::json& claims, const char* key, std::size_t index = 0) {
  if (!claims.contains(key))
    throw UsageError(std::string("check plan: \"claims\" needs \"") + key + "\"");
  const auto& v = claims.at(key);
  if (v.is_string() && index == 0) return v.get<std::string>();
  if (v.is_array() && index < v.size() && v.at(index).is_string())
    return v.at(index).get<std::string>();
  throw UsageError(std::string("check plan: \"claims\".\"") + key + "\" needs " +
                   std::to_string(index + 1) + " data stem(s)");
}

std::vector<std::string> stems_at(const nlohmann::json& claims, const char* key) {
  std::vector<std::string> out;
  for (std::size_t i = 0; claims.contains(key) && i < claims.at(key).size(); ++i)
    out.push_back(stem_at(claims, key, i));
  if (out.empty())
    throw UsageError(std::string("check plan: \"claims\".\"") + key + "\" names no data");
  return out;
}

bool all_bins_converged(const MdResult& m) {
  const auto* e = m.meta.contains("errors") ? &m.meta.at("errors") : nullptr;
  return e && e->contains("all_converged") && e->at("all_converged").get<bool>();
}

// The run's own summary of an observable; a value or error written as null reads as NaN and
// settles nothing.
Observed observed(const MdResult& m, const char* name) {
  const Estimate e = md_summary(m, name);
  const auto* o = m.meta.contains("observables") && m.meta.at("observables").contains(name)
                      ? &m.meta.at("observables").at(name)
                      : nullptr;
  const bool timed = o && o->contains("needed_time_t0") && o->at("needed_time_t0").is_number() &&
                     m.meta.contains("averaged_time_t0");
  return {e.value, e.err, e.converged, timed ? m.meta.at("averaged_time_t0").get<double>() : NAN,
          timed ? o->at("needed_time_t0").get<double>() : NAN};
}

// The exponent of the error's law in t of the summary `name` of the run `stem`, from its nested
// prefixes (data <stem>-convergence, where the scene has them): the slope of the larger error.
void attach_error_law(Claim& c, const DataLocation& where, const std::string& stem,
                      const char* name) {
  const std::string f = where.path(stem + "-convergence");
  if (!std::ifstream(f)) return;
  const nlohmann::json j = read_json_file(f, "convergence result");
  const std::string at = std::string("/slopes/") + name;
  if (!j.contains(nlohmann::json::json_pointer(at))) return;
  const auto& sl = j.at(nlohmann::json::json_pointer(at));
  const auto slope = [&](const char* k) {
    return sl.contains(k) && sl.at(k).is_number() ? sl.at(k).get<double>() : NAN;
  };
  const double blk = slope("error_blocking"), rep = slope("error_replicas");
  const double beta = -(std::isfinite(rep) && !(rep > blk) ? rep : blk);
  if (beta >= kMinBeta && beta <= kMaxBeta) {
    c.beta = beta;
    c.beta_measured = true;
  }
}

std::string scene(const std::string& stem) {
  return "\\texttt{" + latex_text(stem) + "}";
}

// "N = 187, e = 0.9999" of a scene, for the measured column.
std::string system_text(const System& s) {
  return "$N=" + std::to_string(s.N) + "$, $e=" + latex_exact(s.e) + "$";
}

Claim interval_claim(std::string statement, std::string measured, std::string allowed,
                     const Observed& o, double lo, double hi, int digits = 3) {
  Claim c;
  c.statement = std::move(statement);
  c.measured = std::move(measured);
  c.allowed = std::move(allowed);
  c.value = o.value;
  c.error = o.error;
  c.converged = o.converged;
  c.lo = lo;
  c.hi = hi;
  c.digits = digits;
  c.averaged_t0 = o.averaged_t0;
  c.needed_t0 = o.needed_t0;
  return c;
}

// The dilute density of one rod over the free length, Eq. (17), allowed half the one-diameter
// difference from one rod over the range of its centre, 1/(L/d - N), which a continuum
// description does not resolve.
Claim dilute_density_claim(const MdResult& m, const std::string& stem) {
  const double p = commuter_density(m.sys), half = 0.5 * (commuter_centre_density(m.sys) - p);
  return interval_claim("dilute density $1/(L/d-(N-1))$, Eq.~(17)",
                        "$\\tilde n$, $2\\le\\tilde x\\le0.1\\,\\tilde x_1$, " + scene(stem),
                        "$" + latex_number(p, 5) + "\\pm" + latex_number(half, 2) +
                            "$ (half the one-rod difference to $1/(L/d-N)$)",
                        observed_dilute_n(m), p - half, p + half, 5);
}

// Footnote 27: the plateau T̃ ≈ 1 - (N - 1)(1 - e), the leading order of [1 - (1 - e)/2]^{2(N-1)};
// allowed: both forms and their leading-order ambiguity.
Claim plateau_claim(const MdResult& m, const std::string& stem) {
  const double lin = 1 - (m.sys.N - 1) * (1 - m.sys.e), fn = footnote27_temperature(m.sys);
  const double amb = footnote27_ambiguity(m.sys);
  const double lo = std::min(lin, fn) - amb, hi = std::max(lin, fn) + amb;
  return interval_claim(
      "plateau $\\tilde T\\approx1-(N-1)(1-e)$ (footnote 27)",
      "$\\tilde T$ in the dilute window, " + scene(stem) + ", " + system_text(m.sys),
      "$[" + latex_number(lo, 5) + ", " + latex_number(hi, 5) + "]$ (both forms of footnote 27)",
      observed_plateau_T(m), lo, hi, 5);
}

// "An energy loss of approximately 5 %" at N = 567: one significant digit, [4.5, 5.5] %.
Claim five_percent_claim(const MdResult& m, const std::string& stem) {
  const Observed T = observed_plateau_T(m);
  return interval_claim(
      "about 5\\,\\% energy loss at $N=567$ (footnote 27)",
      "$1-\\tilde T$ in the dilute window, " + scene(stem), "$[0.045, 0.055]$ (``about 5\\,\\%'')",
      {1 - T.value, T.error, T.converged, T.averaged_t0, T.needed_t0}, 0.045, 0.055, 3);
}

// The largest x_CM of the traces against the close-packed bound: a strict bound, exact.
Claim x_cm_bound_claim(const std::vector<MdResult>& traces, const std::vector<std::string>& stems) {
  double worst = -kInf;
  std::string where;
  for (std::size_t i = 0; i < traces.size(); ++i) {
    if (traces[i].trace_x_cm.empty()) throw UsageError(traces[i].path + ": no x_CM trace");
    worst = std::max(worst, max_x_cm(traces[i]) - x_cm_bound(traces[i].sys));
    where += (i ? ", " : "") + scene(stems[i]);
  }
  return interval_claim("$x_{\\mathrm{CM}}\\le L-d(N-1)/2$ (Fig.~3)",
                        "largest $\\tilde x_{\\mathrm{CM}}-[L/d-(N-1)/2]$ over the traces " + where,
                        "$\\le0$ (round-off $10^{-9}L/d$)", {worst, 0.0, true}, -kInf,
                        1e-9 * traces.front().sys.L_over_d(), 3);
}

// The mean distance of x_CM below its bound, with its blocking error over the trace.
Observed distance_below_bound(const MdResult& m) {
  std::vector<double> gap;
  for (double x : m.trace_x_cm) gap.push_back(x_cm_bound(m.sys) - x);
  const auto b = observers::blocking_error(gap);
  return {b.mean, b.error, b.converged};
}

// Fig. 3(b): at e = 0.9999 x_CM stays closer to the bound than at e = 0.99.
Claim x_cm_closer_claim(const MdResult& rough, const MdResult& smooth, const std::string& a,
                        const std::string& b) {
  const Observed da = distance_below_bound(rough), db = distance_below_bound(smooth);
  return interval_claim(
      "$x_{\\mathrm{CM}}$ closer to the bound at $e=" + latex_exact(smooth.sys.e) + "$ than at $" +
          latex_exact(rough.sys.e) + "$",
      "mean distance below the bound, " + scene(a) + " minus " + scene(b) + " (blocking errors)",
      "$>0$", {da.value - db.value, std::hypot(da.error, db.error), da.converged && db.converged},
      0.0, kInf, 3);
}

// Fig. 4: the MD spread S falls and the hydrodynamic one grows from the smallest e to the largest.
std::vector<Claim> width_claims(std::vector<WidthRow> w) {
  if (w.size() < 2) throw UsageError("check plan: the claims need at least two width scenes");
  std::sort(w.begin(), w.end(), [](const WidthRow& a, const WidthRow& b) { return a.e < b.e; });
  const WidthRow &lo = w.front(), &hi = w.back();
  const std::string es = "$e=" + latex_exact(hi.e) + "$ minus $e=" + latex_exact(lo.e) + "$";
  // Each S is its run's summary spread_S, with the larger of its blocking and replica errors.
  return {interval_claim(
              "MD transition narrows as $e\\to1$ (Fig.~4(a, b))",
              "MD spread $S$, " + es + ", the runs' errors", "$<0$",
              {hi.md - lo.md, std::hypot(hi.md_err, lo.md_err), hi.md_converged && lo.md_converged},
              -kInf, 0.0, 3),
          interval_claim("hydrodynamic transition widens as $e\\to1$ (Fig.~4(c, d))",
                         "hydrodynamic spread $S$ at one $C$, " + es, "$>0$",
                         {hi.hydro - lo.hydro, 0.0, true}, 0.0, kInf, 3)};
}

// Fig. 6: no energy exchange in the gas, relative to the peak.
Claim exchange_zero_claim(const MdResult& m, const std::string& stem) {
  const Estimate dil = window_largest_magnitude(m.x, m.E, m.E_err, dilute_window(m.sys));
  const double largest = dil.value, err = dil.err;
  const double peak = *std::max_element(m.E.begin(), m.E.end());
  // No collision at all in the window is exact for this run; otherwise the blocking errors
  // must have converged.
  const bool exact = largest == 0 && err == 0;
  return interval_claim(
      "$E_{\\mathrm{exch}}=0$ in the dilute region (Fig.~6)",
      "largest $|E_{\\mathrm{exch}}|$ in the dilute window over the peak, " + scene(stem),
      "$[0, 0.01]$", {largest / peak, err / peak, exact || all_bins_converged(m)}, 0.0, 0.01, 2);
}

// Fig. 6: E_exch peaks at the cluster's edge: within a tenth of the cluster's length of x̃1.
Claim exchange_peak_claim(const MdResult& m, const std::string& stem) {
  Observed o = observed(m, "exch_peak_x");
  o.value -= m.sys.x1_packed();
  const std::string where = scene(stem);
  const double tenth = 0.1 * (m.sys.N - 1);
  return interval_claim(
      "$E_{\\mathrm{exch}}$ peaks at the cluster edge $\\tilde x_1$ (Fig.~6)",
      "position of the largest $E_{\\mathrm{exch}}$ minus $\\tilde x_1=L/d-(N-1)$, " + where,
      "$\\pm" + latex_number(tenth, 3) + "$ (a tenth of the cluster)", o, -tenth, tenth, 3);
}

// Figs. 4, 5: across the dilute region the MD T̃ is flat while the model's falls almost linearly.
// MD: the mean T̃ over the last tenth of the gas, [0.8, 0.9] x̃½ (x̃½: where the MD density
// reaches one half), minus that in the dilute window next to the hot wall. Model: T̃ halfway to
// x̃½, against the straight line from T̃(0) = 1 to 0 at x̃½.
std::vector<Claim> temperature_shape_claims(const MdResult& md, const ModelData& h,
                                            const std::string& md_stem, const std::string& h_stem) {
  const double xh = first_reaching(md.x, md.n, 0.5).value_or(md.sys.x1_packed());
  const Window near = dilute_window(md.sys);
  const Estimate a = window_mean(md.x, md.T, md.T_err, near);
  const Estimate b = window_mean(md.x, md.T, md.T_err, {0.8 * xh, 0.9 * xh});
  const double mid = interpolate(h.x, h.T, 0.5 * xh);
  return {
      interval_claim("MD $\\tilde T$ flat across the dilute region (Figs.~4, 5)",
                     "$\\tilde T$ over $[0.8, 0.9]\\,\\tilde x_{1/2}$ minus next to the wall, " +
                         scene(md_stem),
                     "$[-0.05, 0.05]$ (within 5\\,\\% of $T_0$)",
                     {b.value - a.value, std::hypot(a.err, b.err), all_bins_converged(md)}, -0.05,
                     0.05, 3),
      interval_claim("hydrodynamic $\\tilde T$ falls almost linearly over the dilute region "
                     "(Figs.~4, 5)",
                     "model $\\tilde T$ at $\\tilde x_{1/2}/2$, " + scene(h_stem),
                     "$0.5\\pm0.1$ (the straight line from 1 to 0 at $\\tilde x_{1/2}$)",
                     {mid, 0.0, true}, 0.4, 0.6, 3)};
}

// Fig. 7: the hybrid model's density jumps to the packed value at x̃1 = L/d - (N - 1). The MD's
// reaches one half at x̃½, with the error of the crossing from the bin error and the local slope
// (δx = σ_n / |dñ/dx̃|); allowed within 1 % of the tube, what the paper's figure can show.
Claim hybrid_density_claim(const MdResult& m, const std::string& stem) {
  Observed o{NAN, NAN, all_bins_converged(m)};
  for (std::size_t i = 1; i + 1 < m.x.size(); ++i)
    if (m.n[i] >= 0.5) {
      const double slope = (m.n[i + 1] - m.n[i - 1]) / (m.x[i + 1] - m.x[i - 1]);
      o.value = m.x[i] - m.sys.x1_packed();
      o.error = std::abs(slope) > 0 ? m.n_err[i] / std::abs(slope) : NAN;
      break;
    }
  const double tol = 0.01 * m.sys.L_over_d();
  return interval_claim("localised-exchange model matches the MD density (Fig.~7)",
                        "MD $\\tilde x_{1/2}$ minus the model's step at $\\tilde x_1$, " +
                            scene(stem) + ", " + system_text(m.sys),
                        "$\\pm" + latex_number(tol, 2) + "$ (1\\,\\% of $L/d$)", o, -tol, tol, 3);
}

// Sec. III: the model's Φ̃ and T̃ vanish at a point x̃1 before the wall. The closed form's T̃ at
// the wall is sech²(sN/2) > 0; its log is exact (no statistics).
Claim vanishing_claim(const ModelData& h, const std::string& stem) {
  const double lnTL = h.meta.value("lnT_L", NAN);
  return interval_claim(
      "$\\tilde\\Phi$, $\\tilde T$ vanish at a point $\\tilde x_1<L/d$ (Sec.~III)",
      "$\\log_{10}\\tilde T$ at the elastic wall (closed form), " + scene(stem),
      "$-\\infty$ ($\\tilde T=0$)", {lnTL / std::log(10.0), 0.0, true}, -kInf, -kInf, 4);
}

// Sec. III: one C serves every scene: C fitted on each scene alone, the same within 10 %.
Claim one_c_claim(const ModelData& a, const ModelData& b, const std::string& sa,
                  const std::string& sb) {
  const Estimate ca = fitted_C(a), cb = fitted_C(b);
  const double tol = 0.1 * ca.value;
  return interval_claim("one constant $C$ serves every scene (Sec.~III)",
                        "$C$ fitted on " + scene(sb) + " minus on " + scene(sa),
                        "$\\pm" + latex_number(tol, 2) + "$ (10\\,\\% of $C$)",
                        {cb.value - ca.value, std::hypot(ca.err, cb.err), true}, -tol, tol, 3);
}

// The data stem of a model result's path (data/<stem>[-fidelity].json without the directory).
std::string stem_of(const ModelData& m) {
  const auto slash = m.path.find_last_of('/');
  std::string s = m.path.substr(slash == std::string::npos ? 0 : slash + 1);
  return s.size() > 5 && s.compare(s.size() - 5, 5, ".json") == 0 ? s.substr(0, s.size() - 5) : s;
}

// A claim that uses the fitted C is not settled while that C is not (its fit ran to the bound,
// or the profile it was fitted on is not converged or not stationary), and says why.
Claim unless_c_settled(Claim c, const ModelData& fit) {
  if (!fit_at_bound(fit).empty()) {
    c.converged = false;
    c.measured += " (not settled: the fit of $C$ ran to its bound, no $C$ fits the MD profile)";
  } else if (c.converged && !fitted_C(fit).converged) {
    // Why the profile's S is not converged, the convergence table says.
    c.converged = false;
    c.measured += " (not settled: $C$ of \\texttt{" + latex_text(stem_of(fit)) +
                  "} is not converged, nor is the $S$ of the profile it was fitted on)";
  }
  return c;
}

std::string cell(double v, int digits) {
  if (std::isinf(v)) return v > 0 ? "$\\infty$" : "$-\\infty$";
  return "$" + latex_number(v, digits) + "$";
}

}  // namespace

Observed observed_dilute_n(const MdResult& m) {
  return observed(m, "dilute_n");
}

Observed observed_plateau_T(const MdResult& m) {
  return observed(m, "plateau_T");
}

const char* verdict_name(Verdict v) {
  switch (v) {
    case Verdict::Confirmed:
      return "confirmed";
    case Verdict::Disagrees:
      return "disagrees";
    case Verdict::NotSettled:
      return "not settled";
  }
  return "";
}

Verdict verdict(const Claim& c) {
  if (!c.converged || !std::isfinite(c.value) || !std::isfinite(c.error) || c.error < 0)
    return Verdict::NotSettled;
  const double a = c.value - kClaimSigmas * c.error, b = c.value + kClaimSigmas * c.error;
  if (a >= c.lo && b <= c.hi) return Verdict::Confirmed;
  if (b < c.lo || a > c.hi) return Verdict::Disagrees;
  return Verdict::NotSettled;
}

std::string settling_time(const Claim& c) {
  if (verdict(c) != Verdict::NotSettled || !std::isfinite(c.averaged_t0)) return "";
  const auto t0s = [](double t) { return "$" + latex_number(t, 1) + "\\,t_0$"; };
  if (!c.converged)
    return c.needed_t0 > c.averaged_t0 ? "its error needs " + t0s(c.needed_t0) + " in all"
                                       : std::string();
  double D = kInf;
  for (double end : {c.lo, c.hi})
    if (std::isfinite(end) && std::abs(c.value - end) < kClaimSigmas * c.error)
      D = std::min(D, std::abs(c.value - end));
  if (!(D < kInf)) return "";
  if (D < kAtEnd * c.error) return "at an end of the interval: no run length settles it";
  const double t = c.averaged_t0 * std::pow(kClaimSigmas * c.error / D, 1 / c.beta);
  return "settled by about " + t0s(t) + " in all (error $\\propto t^{-" + latex_number(c.beta, 2) +
         "}$" + (c.beta_measured ? ", measured" : "") + ")";
}

std::vector<Claim> measure_claims(const nlohmann::json& plan, const DataLocation& where,
                                  const std::vector<WidthRow>& widths) {
  if (!plan.contains("claims") || !plan.at("claims").is_object())
    throw UsageError("check plan needs a \"claims\" object naming the data of each claim");
  const auto& cl = plan.at("claims");
  std::vector<Claim> out;
  for (const auto& s : stems_at(cl, "dilute")) {
    out.push_back(dilute_density_claim(load_md(where.path(s)), s));
    attach_error_law(out.back(), where, s, "dilute_n");
  }
  const auto plateau = stems_at(cl, "plateau");
  for (const auto& s : plateau) {
    out.push_back(plateau_claim(load_md(where.path(s)), s));
    attach_error_law(out.back(), where, s, "plateau_T");
  }
  const std::string loss = stem_at(cl, "loss");
  out.push_back(five_percent_claim(load_md(where.path(loss)), loss));
  attach_error_law(out.back(), where, loss, "plateau_T");
  const auto traces = stems_at(cl, "traces");
  std::vector<MdResult> tr;
  for (const auto& s : traces) tr.push_back(load_md(where.path(s)));
  out.push_back(x_cm_bound_claim(tr, traces));
  if (tr.size() < 2) throw UsageError("check plan: \"claims\".\"traces\" needs two scenes");
  out.push_back(x_cm_closer_claim(tr[0], tr[1], traces[0], traces[1]));
  const std::string c0 = stem_at(cl, "C", 0), c1 = stem_at(cl, "C", 1);
  const ModelData ca = load_model(where.path(c0)), cb = load_model(where.path(c1));
  auto widths_claims = width_claims(widths);
  out.push_back(std::move(widths_claims.at(0)));
  out.push_back(unless_c_settled(std::move(widths_claims.at(1)), ca));  // the hydro spread
  const std::string ex = stem_at(cl, "exchange");
  const MdResult exr = load_md(where.path(ex));
  out.push_back(exchange_zero_claim(exr, ex));
  out.push_back(exchange_peak_claim(exr, ex));
  const std::string tm = stem_at(cl, "temperature", 0), th = stem_at(cl, "temperature", 1);
  const ModelData hydro_t = load_model(where.path(th));
  for (auto& c : temperature_shape_claims(load_md(where.path(tm)), hydro_t, tm, th))
    out.push_back(unless_c_settled(std::move(c), ca));
  out.push_back(
      hybrid_density_claim(load_md(where.path(stem_at(cl, "hybrid"))), stem_at(cl, "hybrid")));
  const ModelData vanishing = load_model(where.path(stem_at(cl, "vanishing")));
  out.push_back(unless_c_settled(vanishing_claim(vanishing, stem_at(cl, "vanishing")), ca));
  out.push_back(unless_c_settled(unless_c_settled(one_c_claim(ca, cb, c0, c1), ca), cb));
  return out;
}

void claims_numbers(LatexNumbers& out, const std::vector<Claim>& claims) {
  std::string table;
  int counts[3] = {0, 0, 0};
  for (const auto& c : claims) {
    const Verdict v = verdict(c);
    ++counts[static_cast<int>(v)];
    std::string value = cell(c.value, c.digits);
    if (c.error > 0 && std::isfinite(c.error) && std::isfinite(c.value))
      value = "$" + latex_pm(c.value, c.error) + "$";
    if (!c.converged) value += "\\,(n.c.)";
    table += c.statement + " & " + c.measured + " & " + value + " & " + c.allowed + " & " +
             (v == Verdict::Confirmed   ? "confirmed"
              : v == Verdict::Disagrees ? "\\textbf{disagrees}"
                                        : "\\emph{not settled}") +
             (settling_time(c).empty() ? "" : ": " + settling_time(c)) + "\\\\\n";
  }
  out.set("claims", "table", table);
  out.set("claims", "rows", std::to_string(claims.size()));
  out.set("claims", "confirmed", std::to_string(counts[0]));
  out.set("claims", "disagrees", std::to_string(counts[1]));
  out.set("claims", "notsettled", std::to_string(counts[2]));
  // The counts as a clause: "3 are confirmed, none disagrees and 13 are not settled".
  auto some = [](int n) { return n == 0 ? std::string("none") : std::to_string(n); };
  out.set("claims", "counts",
          some(counts[0]) + " " + plural(counts[0], "is", "are") + " confirmed, " +
              some(counts[1]) + " " +
              plural(counts[1] == 0 ? 1 : counts[1], "disagrees", "disagree") + " and " +
              some(counts[2]) + " " + plural(counts[2], "is", "are") + " not settled");
  out.number("claims", "sigmas", kClaimSigmas, 1);
}

}  // namespace knudsen::pipeline
