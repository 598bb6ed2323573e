#include "pipeline/claims.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <limits>
#include <optional>

#include "common/error.h"
#include "common/json_file.h"
#include "models/exact_solution.h"
#include "observers/blocking.h"
#include "pipeline/measures.h"
#include "pipeline/run_data.h"
#include "runs/gas_statistics.h"
#include "runs/jackknife.h"
#include "runs/summaries.h"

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

// The run's averaging time in all (t0), for the time to settle a claim read off its profile.
double averaged_t0(const MdResult& m) {
  return m.meta.contains("averaged_time_t0") ? m.meta.at("averaged_time_t0").get<double>() : NAN;
}

// Every replica's record of an md result (its raw sums and batch series).
std::vector<runs::ReplicaRecord> records_of(const MdResult& m) {
  return runs::read_md_result(m.path, runs::MdContent::Records).records;
}

// Each replica's own value of the run's summary `name` (runs/summaries.h); `keep`: of the
// batches it marks only.
std::vector<double> replica_numbers(const MdResult& m, const std::vector<runs::ReplicaRecord>& r,
                                    const char* name, const runs::BatchMasks& keep = {}) {
  std::vector<double> out;
  for (const auto& v : runs::replica_values(r, m.sys, m.bin * m.sys.d, name, keep))
    out.push_back(v.value);
  return out;
}

// f of each replica's own profile (runs/jackknife.h).
std::vector<double> per_replica(const MdResult& m, const std::vector<runs::ReplicaRecord>& r,
                                const std::function<double(const runs::ReplicaProfile&)>& f) {
  std::vector<double> out;
  for (int j = 0; j < static_cast<int>(r.size()); ++j)
    out.push_back(f(runs::replica_profile(m, r, j)));
  return out;
}

// Element by element f(a_j, b_j) of two runs' replica values, the first min(R_a, R_b) of each:
// independent runs, so every pair is an independent replica of the difference.
std::vector<double> paired(const std::vector<double>& a, const std::vector<double>& b,
                           const std::function<double(double, double)>& f) {
  std::vector<double> out;
  for (std::size_t j = 0; j < std::min(a.size(), b.size()); ++j) out.push_back(f(a[j], b[j]));
  return out;
}

// The C each replica allows: the jackknife pseudo-values R C - (R - 1) C_(-j) of the fit.
std::vector<double> replica_cs(const ModelData& fit) {
  std::vector<double> out;
  const auto* f = fit.meta.contains("fit") ? &fit.meta.at("fit") : nullptr;
  if (!f || !f->contains("C_leave_one_out") || !f->contains("C")) return out;
  const auto loo = f->at("C_leave_one_out").get<std::vector<double>>();
  const double R = static_cast<double>(loo.size()), C = f->at("C").get<double>();
  for (double c : loo) out.push_back(R * C - (R - 1) * c);
  return out;
}

// The closed-form model of `m` (its scene and closure) at another C; nullopt for C <= 0, where
// the model has no cluster.
std::optional<models::ExactSolution> model_at(const ModelData& m, double C) {
  if (!(C > 0)) return std::nullopt;
  models::HydroProblem pb;
  const auto* params = m.meta.contains("params") ? &m.meta.at("params") : nullptr;
  pb.model = models::parse_model(params && params->contains("model")
                                     ? params->at("model").get<std::string>()
                                     : std::string("vdw"));
  pb.N = m.sys.N;
  pb.L = m.sys.L_over_d();
  pb.epsilon = models::epsilon_of(m.sys.e);
  pb.C = C;
  return models::ExactSolution(pb);
}

// f of the model of `m` at each replica's C of `fit` (NaN where that C is not positive).
std::vector<double> through_c(const ModelData& m, const ModelData& fit,
                              const std::function<double(const models::ExactSolution&)>& f) {
  std::vector<double> out;
  for (double C : replica_cs(fit)) {
    const auto sol = model_at(m, C);
    out.push_back(sol ? f(*sol) : NAN);
  }
  return out;
}

// The model's S (measures.h) in closed form: the rods left of x̃1 beyond the commuter's share.
double exact_spread(const models::ExactSolution& sol, const System& s) {
  return sol.mass_left_of(s.x1_packed()) - commuter_density(s) * s.x1_packed();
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

// Where the dilute region ends, from the MD profile itself: the first bin, scanning from the
// hot wall, whose density exceeds its value in the dilute window next to the wall by kVisible.
double dilute_region_end(const MdResult& m) {
  const double wall = window_mean(m.x, m.n, m.n_err, dilute_window(m.sys)).value;
  return first_reaching(m.x, m.n, (1 + kVisible) * wall).value_or(m.sys.x1_packed());
}

// The dilute window (runs/observables.h) as the measured column says it, with where the dilute
// region of the profile ends, which the window must not reach.
std::string window_text(const MdResult& m) {
  return "$2\\le\\tilde x\\le0.1\\,\\tilde x_1=" + latex_number(dilute_window(m.sys).hi, 3) +
         "$ (the dilute region ends at $\\tilde x=" + latex_number(dilute_region_end(m), 3) + "$)";
}

// The dilute density of one rod over the free length, Eq. (17), allowed half the one-diameter
// difference from one rod over the range of its centre, 1/(L/d - N), which a continuum
// description does not resolve.
Claim dilute_density_claim(const MdResult& m, const std::string& stem, const Observed& o,
                           const std::string& state) {
  const double p = commuter_density(m.sys), half = 0.5 * (commuter_centre_density(m.sys) - p);
  return interval_claim("dilute density $1/(L/d-(N-1))$, Eq.~(17)" + state,
                        "$\\tilde n$, " + window_text(m) + ", " + scene(stem),
                        "$" + latex_number(p, 5) + "\\pm" + latex_number(half, 2) +
                            "$ (half the one-rod difference to $1/(L/d-N)$)",
                        o, p - half, p + half, 5);
}

// Footnote 27: the plateau T̃ ≈ 1 - (N - 1)(1 - e), the leading order of [1 - (1 - e)/2]^{2(N-1)};
// allowed: both forms and their leading-order ambiguity.
Claim plateau_claim(const MdResult& m, const std::string& stem, const Observed& o,
                    const std::string& state) {
  const double lin = 1 - (m.sys.N - 1) * (1 - m.sys.e), fn = footnote27_temperature(m.sys);
  const double amb = footnote27_ambiguity(m.sys);
  const double lo = std::min(lin, fn) - amb, hi = std::max(lin, fn) + amb;
  return interval_claim(
      "plateau $\\tilde T\\approx1-(N-1)(1-e)$ (footnote 27)" + state,
      "$\\tilde T$, " + window_text(m) + ", " + scene(stem) + ", " + system_text(m.sys),
      "$[" + latex_number(lo, 5) + ", " + latex_number(hi, 5) + "]$ (both forms of footnote 27)", o,
      lo, hi, 5);
}

// "An energy loss of approximately 5 %" at N = 567: one significant digit, [4.5, 5.5] %.
Claim five_percent_claim(const MdResult& m, const std::string& stem) {
  const Observed T = observed_plateau_T(m);
  return interval_claim("about 5\\,\\% energy loss at $N=567$ (footnote 27)",
                        "$1-\\tilde T$, " + window_text(m) + ", " + scene(stem),
                        "$[0.045, 0.055]$ (``about 5\\,\\%'')",
                        {1 - T.value, T.error, T.converged, T.averaged_t0, T.needed_t0}, 0.045,
                        0.055, 3);
}

// The paper's steady state is always one rod in the gas: the fraction of the time with k >= 2,
// allowed below 1 %. Its error is the replicas' scatter (runs/gas_statistics.h), converged when
// every replica met kDeep episodes (the rule of ten of runs/summaries.h).
Claim one_rod_claim(const std::vector<runs::ReplicaRecord>& records, const std::string& stem) {
  const runs::GasStatistics g = runs::gas_statistics(records);
  const runs::HighFraction f = runs::high_fraction(g);
  const bool enough = !g.episodes_per_replica.empty() &&
                      std::all_of(g.episodes_per_replica.begin(), g.episodes_per_replica.end(),
                                  [](std::uint64_t n) { return n >= runs::kDeep; });
  Claim c = interval_claim("the steady state is one rod in the gas (Sec.~II)",
                           "fraction of the time with $k\\ge2$ rods in the gas, " + scene(stem),
                           "$[0, 0.01]$ (``always'': under 1\\,\\% of the time)",
                           {f.value, f.error, enough}, 0.0, 0.01, 3);
  c.replicas = g.high_fraction_per_replica;
  return c;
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

// Fig. 4: from the smallest e to the largest the MD spread S falls and the hydrodynamic one
// grows, each by a relative change a reader of the figure sees (kVisible). The MD rows' replica
// values are paired across the two runs; the model's are the closed form at each replica's C.
std::vector<Claim> width_claims(std::vector<WidthRow> w, const ModelData& fit) {
  if (w.size() < 2) throw UsageError("check plan: the claims need at least two width scenes");
  std::sort(w.begin(), w.end(), [](const WidthRow& a, const WidthRow& b) { return a.e < b.e; });
  const WidthRow &lo = w.front(), &hi = w.back();
  const std::string es = "$e=" + latex_exact(hi.e) + "$ over $e=" + latex_exact(lo.e) + "$";
  const auto change = [](double a, double b) { return b / a - 1; };
  const std::string visible = latex_number(100 * kVisible, 2) + "\\,\\%";
  // Each S is its run's summary spread_S, with the larger of its blocking and replica errors;
  // the error of the ratio by first-order propagation.
  const double rel = std::hypot(hi.md_err / hi.md, lo.md_err / lo.md) * hi.md / lo.md;
  Claim md = interval_claim(
      "MD transition narrows as $e\\to1$ (Fig.~4(a, b))",
      "relative change of the MD spread $S$, " + es + ", the runs' errors",
      "$\\le-" + latex_number(kVisible, 2) + "$ (a visible narrowing, " + visible + ")",
      {change(lo.md, hi.md), rel, hi.md_converged && lo.md_converged}, -kInf, -kVisible, 3);
  md.key = "narrows";
  md.replicas = paired(lo.md_replicas, hi.md_replicas, change);
  Claim hydro = interval_claim(
      "hydrodynamic transition widens as $e\\to1$ (Fig.~4(c, d))",
      "relative change of the hydrodynamic spread $S$ at one $C$, " + es,
      "$\\ge" + latex_number(kVisible, 2) + "$ (a visible widening, " + visible + ")",
      {change(lo.hydro, hi.hydro), 0.0, true}, kVisible, kInf, 3);
  hydro.key = "widens";
  if (lo.hydro_model && hi.hydro_model) {
    const auto S = [&](const ModelData& m) {
      return through_c(m, fit,
                       [&](const models::ExactSolution& sol) { return exact_spread(sol, m.sys); });
    };
    hydro.replicas = paired(S(*lo.hydro_model), S(*hi.hydro_model), change);
    hydro.through_c = true;
  }
  return {md, hydro};
}

// Fig. 6: no energy exchange in the gas, relative to the peak (a magnitude: no lower end).
Claim exchange_zero_claim(const MdResult& m, const std::string& stem) {
  const Estimate dil = window_largest_magnitude(m.x, m.E, m.E_err, dilute_window(m.sys));
  const double largest = dil.value, err = dil.err;
  const double peak = *std::max_element(m.E.begin(), m.E.end());
  // No collision at all in the window is exact for this run; otherwise the blocking errors
  // must have converged.
  const bool exact = largest == 0 && err == 0;
  return interval_claim(
      "$E_{\\mathrm{exch}}=0$ in the dilute region (Fig.~6)",
      "largest $|E_{\\mathrm{exch}}|$ over the peak, " + window_text(m) + ", " + scene(stem),
      "$\\le0.01$", {largest / peak, err / peak, exact || all_bins_converged(m), averaged_t0(m)},
      -kInf, 0.01, 2);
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
// MD: the relative change of the mean T̃ from the dilute window next to the hot wall to the last
// fifth of the dilute region, [0.8, 1] x̃_g (x̃_g: dilute_region_end), each replica's from its
// own profile. Model: T̃ halfway to x̃½ (where the MD density reaches one half), against the
// straight line from T̃(0) = 1 to 0 at x̃½, at the fitted C and at each replica's.
std::vector<Claim> temperature_shape_claims(const MdResult& md,
                                            const std::vector<runs::ReplicaRecord>& records,
                                            const ModelData& h, const ModelData& fit,
                                            const std::string& md_stem, const std::string& h_stem) {
  const double xh = first_reaching(md.x, md.n, 0.5).value_or(md.sys.x1_packed());
  const double xg = dilute_region_end(md);
  const Window near = dilute_window(md.sys), far{0.8 * xg, xg};
  const Estimate a = window_mean(md.x, md.T, md.T_err, near);
  const Estimate b = window_mean(md.x, md.T, md.T_err, far);
  const double mid = interpolate(h.x, h.T, 0.5 * xh);
  Claim flat = interval_claim(
      "MD $\\tilde T$ flat across the dilute region (Figs.~4, 5)",
      "relative change of $\\tilde T$ from $2\\le\\tilde x\\le" + latex_number(near.hi, 3) +
          "$ to $[" + latex_number(far.lo, 3) + ", " + latex_number(far.hi, 3) +
          "]$, the dilute region ending where $\\tilde n$ first exceeds its wall value by " +
          latex_number(100 * kVisible, 2) + "\\,\\%, " + scene(md_stem),
      "$(-" + latex_number(kVisible, 2) + ", " + latex_number(kVisible, 2) +
          ")$ (no visible change)",
      {b.value / a.value - 1, std::hypot(a.err / a.value, b.err / b.value) * b.value / a.value,
       all_bins_converged(md), averaged_t0(md)},
      -kVisible, kVisible, 3);
  flat.key = "flat";
  flat.replicas = per_replica(md, records, [&](const runs::ReplicaProfile& p) {
    const double t0 = window_mean(md.x, p.T, md.T_err, near).value;
    return window_mean(md.x, p.T, md.T_err, far).value / t0 - 1;
  });
  Claim linear = interval_claim(
      "hydrodynamic $\\tilde T$ falls almost linearly over the dilute region (Figs.~4, 5)",
      "model $\\tilde T$ at $\\tilde x_{1/2}/2$, " + scene(h_stem),
      "$0.5\\pm0.1$ (the straight line from 1 to 0 at $\\tilde x_{1/2}$)", {mid, 0.0, true}, 0.4,
      0.6, 3);
  linear.key = "linear";
  linear.replicas = through_c(
      h, fit, [&](const models::ExactSolution& sol) { return sol.at_position(0.5 * xh).T; });
  linear.through_c = true;
  return {flat, linear};
}

// Where ñ first reaches one half (bin centre), the error of the crossing from the bin error and
// the local slope (δx = σ_n / |dñ/dx̃|); NaN if it never does.
Estimate half_crossing(const std::vector<double>& x, const std::vector<double>& n,
                       const std::vector<double>& n_err) {
  for (std::size_t i = 1; i + 1 < x.size(); ++i)
    if (n[i] >= 0.5) {
      const double slope = (n[i + 1] - n[i - 1]) / (x[i + 1] - x[i - 1]);
      return {x[i], std::abs(slope) > 0 ? n_err[i] / std::abs(slope) : NAN};
    }
  return {NAN, NAN};
}

// Fig. 7: the hybrid model's density jumps to the packed value at x̃1 = L/d - (N - 1). The MD's
// reaches one half at x̃½; allowed within 1 % of the tube, what the paper's figure can show.
Claim hybrid_density_claim(const MdResult& m, const std::vector<runs::ReplicaRecord>& records,
                           const std::string& stem) {
  const Estimate h = half_crossing(m.x, m.n, m.n_err);
  const double tol = 0.01 * m.sys.L_over_d(), x1 = m.sys.x1_packed();
  Claim c =
      interval_claim("localised-exchange model matches the MD density (Fig.~7)",
                     "MD $\\tilde x_{1/2}$ minus the model's step at $\\tilde x_1$, " +
                         scene(stem) + ", " + system_text(m.sys),
                     "$\\pm" + latex_number(tol, 2) + "$ (1\\,\\% of $L/d$)",
                     {h.value - x1, h.err, all_bins_converged(m), averaged_t0(m)}, -tol, tol, 3);
  c.key = "hybrid";
  c.replicas = per_replica(m, records, [&](const runs::ReplicaProfile& p) {
    return half_crossing(m.x, p.n, m.n_err).value - x1;
  });
  return c;
}

// Sec. III: the model's Φ̃ and T̃ vanish at a point x̃1 before the wall. The closed form's T̃ at
// the wall is sech²(sN/2) > 0; its log is exact (no statistics).
Claim vanishing_claim(const ModelData& h, const ModelData& fit, const std::string& stem) {
  const double lnTL = h.meta.value("lnT_L", NAN);
  Claim c = interval_claim(
      "$\\tilde\\Phi$, $\\tilde T$ vanish at a point $\\tilde x_1<L/d$ (Sec.~III)",
      "$\\log_{10}\\tilde T$ at the elastic wall (closed form), " + scene(stem),
      "$-\\infty$ ($\\tilde T=0$)", {lnTL / std::log(10.0), 0.0, true}, -kInf, -kInf, 4);
  c.key = "vanish";
  c.replicas = through_c(
      h, fit, [](const models::ExactSolution& sol) { return sol.lnT_L() / std::log(10.0); });
  c.through_c = true;
  return c;
}

// Sec. III: one C serves every scene: C fitted on each scene alone, the same within 10 %. The
// replicas' Cs of the two fits, paired.
Claim one_c_claim(const ModelData& a, const ModelData& b, const std::string& sa,
                  const std::string& sb) {
  const Estimate ca = fitted_C(a), cb = fitted_C(b);
  const double tol = 0.1 * ca.value;
  Claim c = interval_claim("one constant $C$ serves every scene (Sec.~III)",
                           "$C$ fitted on " + scene(sb) + " minus on " + scene(sa),
                           "$\\pm" + latex_number(tol, 2) + "$ (10\\,\\% of $C$)",
                           {cb.value - ca.value, std::hypot(ca.err, cb.err), true}, -tol, tol, 3);
  c.key = "onec";
  c.replicas = paired(replica_cs(a), replica_cs(b), [](double x, double y) { return y - x; });
  c.through_c = true;
  return c;
}

// The data stem of a model result's path (data/<stem>[-fidelity].json without the directory).
std::string stem_of(const ModelData& m) {
  const auto slash = m.path.find_last_of('/');
  std::string s = m.path.substr(slash == std::string::npos ? 0 : slash + 1);
  return s.size() > 5 && s.compare(s.size() - 5, 5, ".json") == 0 ? s.substr(0, s.size() - 5) : s;
}

// A claim that uses the fitted C has no error route while that C is not settled (its fit ran to
// the bound, or the profile it was fitted on is not converged or not stationary), and says why.
Claim unless_c_settled(Claim c, const ModelData& fit) {
  if (!fit_at_bound(fit).empty()) {
    c.converged = false;
    c.replicas.clear();  // no C fits: the replicas' Cs say nothing either
    c.unsettled = "the fit of $C$ ran to its bound, no $C$ fits the MD profile";
  } else if (c.converged && !fitted_C(fit).converged) {
    // Why the profile's S is not converged, the convergence table says.
    c.converged = false;
    c.unsettled = "$C$ of \\texttt{" + latex_text(stem_of(fit)) +
                  "} is not converged, nor is the $S$ of the profile it was fitted on";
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

const char* route_name(Route r) {
  switch (r) {
    case Route::Error:
      return "error";
    case Route::Replicas:
      return "replicas";
    case Route::ThroughC:
      return "through C";
    case Route::None:
      return "none";
  }
  return "";
}

Verdict sign_test(const std::vector<double>& values, double lo, double hi) {
  if (static_cast<int>(values.size()) < kMinReplicas) return Verdict::NotSettled;
  bool below = true, above = true, inside = true;
  for (double v : values) {
    if (std::isnan(v)) return Verdict::NotSettled;
    below = below && v < lo;
    above = above && v > hi;
    inside = inside && v >= lo && v <= hi;
  }
  return inside ? Verdict::Confirmed : below || above ? Verdict::Disagrees : Verdict::NotSettled;
}

Decision decide(const Claim& c) {
  if (c.converged) {
    if (!std::isfinite(c.value) || !std::isfinite(c.error) || c.error < 0) return {};
    const double a = c.value - kClaimSigmas * c.error, b = c.value + kClaimSigmas * c.error;
    if (a >= c.lo && b <= c.hi) return {Verdict::Confirmed, Route::Error};
    if (b < c.lo || a > c.hi) return {Verdict::Disagrees, Route::Error};
    return {};
  }
  const Verdict v = sign_test(c.replicas, c.lo, c.hi);
  if (v == Verdict::NotSettled) return {};
  return {v, c.through_c ? Route::ThroughC : Route::Replicas};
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
  // The key of a claim of scene `stem`: "dilute-fig5-N187".
  const auto keyed = [&out](const std::string& what, const std::string& stem) {
    out.back().key = what + "-" + stem;
  };
  const std::string k1 = " at $k=1$ (one-commuter batches)";
  for (const auto& s : stems_at(cl, "dilute")) {
    const MdResult m = load_md(where.path(s));
    const auto records = records_of(m);
    out.push_back(dilute_density_claim(m, s, observed_dilute_n(m), ""));
    attach_error_law(out.back(), where, s, "dilute_n");
    out.back().replicas = replica_numbers(m, records, "dilute_n");
    keyed("dilute", s);
    const runs::OneCommuter one = runs::one_commuter(records, m.sys, m.bin * m.sys.d);
    out.push_back(dilute_density_claim(
        m, s, {one.n.value, one.n.error, one.n.converged, one.time * averaged_t0(m)}, k1));
    out.back().replicas = one.n_replicas;
    keyed("dilute1", s);
    out.push_back(one_rod_claim(records, s));
    out.back().averaged_t0 = averaged_t0(m);
    keyed("onerod", s);
  }
  for (const auto& s : stems_at(cl, "plateau")) {
    const MdResult m = load_md(where.path(s));
    const auto records = records_of(m);
    out.push_back(plateau_claim(m, s, observed_plateau_T(m), ""));
    attach_error_law(out.back(), where, s, "plateau_T");
    out.back().replicas = replica_numbers(m, records, "plateau_T");
    keyed("plateau", s);
    const runs::OneCommuter one = runs::one_commuter(records, m.sys, m.bin * m.sys.d);
    out.push_back(plateau_claim(
        m, s, {one.T.value, one.T.error, one.T.converged, one.time * averaged_t0(m)}, k1));
    out.back().replicas = one.T_replicas;
    keyed("plateau1", s);
  }
  const std::string loss = stem_at(cl, "loss");
  const MdResult lossr = load_md(where.path(loss));
  out.push_back(five_percent_claim(lossr, loss));
  attach_error_law(out.back(), where, loss, "plateau_T");
  for (double T : replica_numbers(lossr, records_of(lossr), "plateau_T"))
    out.back().replicas.push_back(1 - T);
  out.back().key = "loss";
  const auto traces = stems_at(cl, "traces");
  std::vector<MdResult> tr;
  for (const auto& s : traces) tr.push_back(load_md(where.path(s)));
  out.push_back(x_cm_bound_claim(tr, traces));
  out.back().key = "xcmbound";
  if (tr.size() < 2) throw UsageError("check plan: \"claims\".\"traces\" needs two scenes");
  out.push_back(x_cm_closer_claim(tr[0], tr[1], traces[0], traces[1]));
  out.back().key = "xcmcloser";
  const std::string c0 = stem_at(cl, "C", 0), c1 = stem_at(cl, "C", 1);
  const ModelData ca = load_model(where.path(c0)), cb = load_model(where.path(c1));
  auto widths_claims = width_claims(widths, ca);
  out.push_back(std::move(widths_claims.at(0)));
  out.push_back(unless_c_settled(std::move(widths_claims.at(1)), ca));  // the hydro spread
  const std::string ex = stem_at(cl, "exchange");
  const MdResult exr = load_md(where.path(ex));
  out.push_back(exchange_zero_claim(exr, ex));
  out.back().key = "exchzero";
  out.push_back(exchange_peak_claim(exr, ex));
  out.back().key = "exchpeak";
  for (double x : replica_numbers(exr, records_of(exr), "exch_peak_x"))
    out.back().replicas.push_back(x - exr.sys.x1_packed());
  const std::string tm = stem_at(cl, "temperature", 0), th = stem_at(cl, "temperature", 1);
  const ModelData hydro_t = load_model(where.path(th));
  const MdResult tmr = load_md(where.path(tm));
  for (auto& c : temperature_shape_claims(tmr, records_of(tmr), hydro_t, ca, tm, th))
    out.push_back(c.through_c ? unless_c_settled(std::move(c), ca) : std::move(c));
  const std::string hy = stem_at(cl, "hybrid");
  const MdResult hyr = load_md(where.path(hy));
  out.push_back(hybrid_density_claim(hyr, records_of(hyr), hy));
  const ModelData vanishing = load_model(where.path(stem_at(cl, "vanishing")));
  out.push_back(unless_c_settled(vanishing_claim(vanishing, ca, stem_at(cl, "vanishing")), ca));
  out.push_back(unless_c_settled(unless_c_settled(one_c_claim(ca, cb, c0, c1), ca), cb));
  return out;
}

void claims_numbers(LatexNumbers& out, const std::vector<Claim>& claims) {
  std::string table;
  int counts[3] = {0, 0, 0};
  for (const auto& c : claims) {
    const Decision d = decide(c);
    ++counts[static_cast<int>(d.verdict)];
    std::string value = cell(c.value, c.digits);
    if (c.error > 0 && std::isfinite(c.error) && std::isfinite(c.value))
      value = "$" + latex_pm(c.value, c.error) + "$";
    if (!c.converged) value += "\\,(n.c.)";
    std::string why;
    if (d.verdict == Verdict::NotSettled) {
      why = settling_time(c);
      if (!c.unsettled.empty()) why = c.unsettled + (why.empty() ? "" : "; " + why);
    }
    const std::string word = d.verdict == Verdict::Confirmed   ? "confirmed"
                             : d.verdict == Verdict::Disagrees ? "\\textbf{disagrees}"
                                                               : "\\emph{not settled}";
    table += c.statement + " & " + c.measured + " & " + value + " & " + c.allowed + " & " + word +
             (d.route == Route::None ? "" : std::string(" (") + route_name(d.route) + ")") +
             (why.empty() ? "" : ": " + why) + "\\\\\n";
    if (!c.key.empty()) {
      out.set("claims", c.key, verdict_name(d.verdict));
      out.set("claims", c.key + "route", route_name(d.route));
      out.set("claims", c.key + "v",
              c.error > 0 && std::isfinite(c.error) ? latex_pm(c.value, c.error)
                                                    : latex_number(c.value, c.digits));
      // The range of the sign test's values ("--" without any), defined for every claim so
      // that the report builds at every fidelity.
      const auto [a, b] = std::minmax_element(c.replicas.begin(), c.replicas.end());
      const bool any = !c.replicas.empty();
      out.set("claims", c.key + "lo", any ? latex_number(*a, c.digits) : "--");
      out.set("claims", c.key + "hi", any ? latex_number(*b, c.digits) : "--");
    }
  }
  // The claims that disagree, as \item lines for the report's list of disagreements.
  std::string disagree;
  for (const auto& c : claims) {
    const Decision d = decide(c);
    if (d.verdict != Verdict::Disagrees) continue;
    const std::string value = c.error > 0 && std::isfinite(c.error)
                                  ? "$" + latex_pm(c.value, c.error) + "$"
                                  : cell(c.value, c.digits);
    disagree += "\\item " + c.statement + ": " + c.measured + ", " + value + " against " +
                c.allowed + " (route: " + route_name(d.route) + ").\n";
  }
  out.set("claims", "disagreeitems", disagree.empty() ? "\\item none." : disagree);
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
  out.number("claims", "level", kSignLevel, 2);
  out.set("claims", "minreplicas", std::to_string(kMinReplicas));
  out.number("claims", "visible", 100 * kVisible, 2);
}

namespace {
// Seven significant digits: what the table shows and more, and the same text on every build of
// the same data (claims.json is compared as text by make release-check). Infinite ends as
// "inf"/"-inf" strings, NaN as null.
nlohmann::json rounded(double v) {
  if (std::isnan(v)) return nullptr;
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char b[32];
  std::snprintf(b, sizeof b, "%.7g", v);
  return std::stod(b);
}
}  // namespace

nlohmann::json claims_json(const std::vector<Claim>& claims, nlohmann::json one_commuter) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& c : claims) {
    const Decision d = decide(c);
    nlohmann::json values = nlohmann::json::array();
    for (double v : c.replicas) values.push_back(rounded(v));
    rows.push_back(
        {{"key", c.key},
         {"claim", c.statement},
         {"measured", c.measured},
         {"value", rounded(c.value)},
         {"error", rounded(c.error)},
         {"converged", c.converged},
         {"allowed", {rounded(c.lo), rounded(c.hi)}},
         {"allowed_text", c.allowed},
         {"verdict", verdict_name(d.verdict)},
         {"route", route_name(d.route)},
         {"sign_test_values", values},
         {"sign_test_values_are",
          c.through_c ? "the model at each replica's C" : "each replica's own value"},
         {"time_to_settle", d.verdict == Verdict::NotSettled ? nlohmann::json(settling_time(c))
                                                             : nlohmann::json(nullptr)},
         {"not_settled_because", c.unsettled.empty() || d.verdict != Verdict::NotSettled
                                     ? nlohmann::json(nullptr)
                                     : nlohmann::json(c.unsettled)}});
  }
  return {{"rule",
           {{"sigmas", kClaimSigmas},
            {"sign_test_level", kSignLevel},
            {"sign_test_min_replicas", kMinReplicas},
            {"visible_change", kVisible},
            {"definition", "docs/claims.md"}}},
          {"claims", rows},
          {"one_commuter", std::move(one_commuter)}};
}

nlohmann::json one_commuter_numbers(LatexNumbers& out, const DataLocation& where,
                                    const std::vector<std::string>& md_scenes) {
  nlohmann::json j = nlohmann::json::object();
  std::string table;
  for (const auto& stem : md_scenes) {
    const MdResult m = load_md(where.path(stem));
    const auto records = records_of(m);
    const runs::OneCommuter one = runs::one_commuter(records, m.sys, m.bin * m.sys.d);
    const runs::HighFraction high = runs::high_fraction(runs::gas_statistics(records));
    const Observed n = observed_dilute_n(m), T = observed_plateau_T(m);
    const double K = commuter_density(m.sys), Cc = commuter_centre_density(m.sys);
    const double fn = footnote27_temperature(m.sys);
    out.pm(stem, "ndilone", one.n.value, one.n.error);
    out.pm(stem, "Tdilone", one.T.value, one.T.error);
    out.pm(stem, "highfrac", high.value, high.error);
    out.pm(stem, "highfracpct", 100 * high.value, 100 * high.error);
    out.number(stem, "ndiloneKsig", (one.n.value - K) / one.n.error, 2);
    out.number(stem, "ndilCrel", 100 * (n.value / Cc - 1), 2);
    out.number(stem, "Tdilonefn", (one.T.value - fn) / one.T.error, 2);
    out.set(stem, "Tdilonewhere", one.T.value > fn ? "above" : "below");
    const auto all = replica_numbers(m, records, "dilute_n");
    if (!all.empty()) {
      const auto [a, b] = std::minmax_element(all.begin(), all.end());
      out.number(stem, "ndilrepmin", 100 * (*a / Cc - 1), 2);
      out.number(stem, "ndilrepmax", 100 * (*b / Cc - 1), 2);
    }
    out.number(stem, "ndiloneCsig", (one.n.value - Cc) / one.n.error, 2);
    const auto pm = [](double v, double e) {
      return std::isfinite(e) && e > 0 ? "$" + latex_pm(v, e) + "$"
                                       : "$" + latex_number(v, 4) + "$";
    };
    const auto conv = [](bool c) { return std::string(c ? "" : "\\,(n.c.)"); };
    table += "\\texttt{" + latex_text(stem) + "} & " + pm(high.value, high.error) + " & " +
             latex_number(100 * one.time, 3) + "\\,\\% & " + pm(n.value, n.error) +
             conv(n.converged) + " & " + pm(one.n.value, one.n.error) + conv(one.n.converged) +
             " & $" + latex_number((one.n.value - K) / one.n.error, 2) + "$ & $" +
             latex_number((one.n.value - Cc) / one.n.error, 2) + "$ & " + pm(T.value, T.error) +
             conv(T.converged) + " & " + pm(one.T.value, one.T.error) + conv(one.T.converged) +
             " & $" + latex_number(fn, 4) + "$\\\\\n";
    const auto summary = [](const runs::Summary& x, const std::vector<double>& reps) {
      nlohmann::json r = nlohmann::json::array();
      for (double v : reps) r.push_back(rounded(v));
      return nlohmann::json{{"value", rounded(x.value)},
                            {"error", rounded(x.error)},
                            {"converged", x.converged},
                            {"not_converged_because", x.reason()},
                            {"replicas", r}};
    };
    j[stem] = {
        {"time_kept", rounded(one.time)},
        {"fraction_k_ge_2", {{"value", rounded(high.value)}, {"error", rounded(high.error)}}},
        {"dilute_n", summary(one.n, one.n_replicas)},
        {"plateau_T", summary(one.T, one.T_replicas)},
        {"eq17_free_length", rounded(K)},
        {"centre_range", rounded(Cc)},
        {"footnote27", rounded(fn)}};
  }
  out.set("onecommuter", "table", table);
  return j;
}

}  // namespace knudsen::pipeline
