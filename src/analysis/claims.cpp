#include "analysis/claims.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <optional>

#include "analysis/measures.h"
#include "analysis/run_data.h"
#include "analysis/tolerances.h"
#include "common/error.h"
#include "common/json_file.h"
#include "models/exact_solution.h"
#include "observers/blocking.h"
#include "runs/gas_statistics.h"
#include "runs/jackknife.h"
#include "runs/summaries.h"

namespace knudsen::analysis {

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

// One row of a claim: the measurement `o` of scene `stem` against the band `b`.
Claim row(const std::string& group, const std::string& stem, ClaimFacts facts, const Observed& o,
          const Band& b, int digits = 3) {
  Claim c;
  c.group = group;
  c.scene = stem;
  c.key = stem.empty() ? group : group + "-" + stem;
  c.facts = std::move(facts);
  c.source = b.source;
  c.source_text = b.why;
  c.source_value = b.value;
  c.value = o.value;
  c.error = o.error;
  c.converged = o.converged;
  c.lo = b.lo;
  c.hi = b.hi;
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

// The facts of a row on one scene's dilute window, and its boundary region where it has one.
ClaimFacts on_window(const MdResult& m, const std::string& stem) {
  ClaimFacts f;
  f.stems = {stem};
  f.window_hi = dilute_window(m.sys).hi;
  return f;
}

ClaimFacts with_system(ClaimFacts f, const System& s) {
  f.N = s.N;
  f.e = s.e;
  return f;
}

ClaimFacts with_boundary(ClaimFacts f, Window b) {
  f.boundary = b;
  return f;
}

ClaimFacts on_scenes(std::vector<std::string> stems) {
  ClaimFacts f;
  f.stems = std::move(stems);
  return f;
}

// A change from `rough` to `sharp`: their e and the widths it relates.
ClaimFacts change_facts(std::vector<std::string> stems, double e_rough, double e_sharp,
                        double wa = NAN, double wb = NAN) {
  ClaimFacts f = on_scenes(std::move(stems));
  f.e_rough = e_rough;
  f.e_sharp = e_sharp;
  f.width_rough = wa;
  f.width_sharp = wb;
  return f;
}

}  // namespace

Claim eq17_claim(const MdResult& m, const std::string& stem, const Observed& o) {
  const Window b = boundary_region(m);
  return row("eq17", stem, with_boundary(on_window(m, stem), b), o, eq17_band(b), 5);
}

Claim plateau_claim(const MdResult& m, const std::string& stem, const Observed& o) {
  return row("plateau", stem, with_system(on_window(m, stem), m.sys), o, footnote27_band(m.sys), 5);
}

Claim energy_loss_claim(const MdResult& m, const std::string& stem) {
  const Observed T = observed_plateau_T(m);
  return row("loss", "", on_window(m, stem),
             {1 - T.value, T.error, T.converged, T.averaged_t0, T.needed_t0},
             energy_loss_band(m.sys), 3);
}

Claim one_rod_claim(const std::vector<runs::ReplicaRecord>& records, const std::string& stem) {
  const runs::GasStatistics g = runs::gas_statistics(records);
  const runs::HighFraction f = runs::high_fraction(g);
  // Converged when every replica met kDeep episodes (the rule of ten of runs/summaries.h).
  const bool enough = !g.episodes_per_replica.empty() &&
                      std::all_of(g.episodes_per_replica.begin(), g.episodes_per_replica.end(),
                                  [](std::uint64_t n) { return n >= runs::kDeep; });
  Claim c = row("onerod", stem, on_scenes({stem}), {f.value, f.error, enough}, one_rod_band(), 3);
  c.replicas = g.high_fraction_per_replica;
  return c;
}

Claim x_cm_bound_claim(const MdResult& trace, const std::string& stem) {
  if (trace.trace_x_cm.empty()) throw UsageError(trace.path + ": no x_CM trace");
  const double L = trace.sys.L_over_d();
  return row("xcmbound", stem, on_scenes({stem}),
             {max_x_cm(trace) - x_cm_bound(trace.sys), 0.0, true},
             {-kInf, 1e-9 * L, ToleranceSource::PaperNumber,
              "\"the maximal value of x_CM = L - d(N - 1)/2 corresponding to a close-packed "
              "cluster\" (Fig. 3): a strict bound, to the round-off 1e-9 L/d of the trace",
              ""},
             3);
}

namespace {

// The mean distance of x_CM below its bound, with its blocking error over the trace.
Observed distance_below_bound(const MdResult& m) {
  std::vector<double> gap;
  for (double x : m.trace_x_cm) gap.push_back(x_cm_bound(m.sys) - x);
  const auto b = observers::blocking_error(gap);
  return {b.mean, b.error, b.converged};
}

}  // namespace

Claim x_cm_closer_claim(const MdResult& rough, const MdResult& smooth, const std::string& a,
                        const std::string& b) {
  const Observed da = distance_below_bound(rough), db = distance_below_bound(smooth);
  return row("xcmcloser", "", change_facts({a, b}, rough.sys.e, smooth.sys.e),
             {da.value - db.value, std::hypot(da.error, db.error), da.converged && db.converged},
             {0.0, kInf, ToleranceSource::PaperNumber,
              "\"x_CM stays much closer to this maximal value\" (Fig. 3(b)): a positive difference "
              "(the paper's \"much\" gives no number, so the direction is tested)",
              ""},
             3);
}

namespace {

// A change that a reader of the paper's figure sees (b).
Band visible_change(double lo, double hi, const std::string& figure) {
  return {lo, hi, ToleranceSource::PaperFigure,
          "a relative change of " + std::to_string(static_cast<int>(100 * kVisible)) +
              " %, the least a reader of " + figure + " sees",
          ""};
}

// The relative change b/a - 1 with the error of the replicas' paired changes (their standard
// deviation over sqrt(R)); a width has no blocking estimate, so it is never converged and the
// replicas decide.
Observed relative_change(double a, double b, const std::vector<double>& paired_changes) {
  double mean = 0, var = 0;
  const double R = static_cast<double>(paired_changes.size());
  for (double v : paired_changes) mean += v / R;
  for (double v : paired_changes) var += (v - mean) * (v - mean) / (R - 1);
  return {b / a - 1, R >= 2 ? std::sqrt(var / R) : NAN, false};
}

double length(Window w) {
  return w.hi - w.lo;
}

}  // namespace

std::vector<Claim> narrowing_claims(const MdResult& rough, const MdResult& sharp,
                                    const std::vector<runs::ReplicaRecord>& rough_records,
                                    const std::vector<runs::ReplicaRecord>& sharp_records,
                                    const std::string& a, const std::string& b) {
  const Band band = visible_change(-kInf, -kVisible, "Fig. 4(a, b)");
  std::vector<Claim> out;
  for (const bool density : {true, false}) {
    const auto width = [&](const MdResult& m, const std::vector<double>& v) {
      return length(density ? rise_region(m.x, v, dilute_window(m.sys))
                            : fall_region(m.x, v, dilute_window(m.sys)));
    };
    const auto own = [&](const MdResult& m, const std::vector<runs::ReplicaRecord>& r) {
      return per_replica(
          m, r, [&](const runs::ReplicaProfile& p) { return width(m, density ? p.n : p.T); });
    };
    const double wa = width(rough, density ? rough.n : rough.T);
    const double wb = width(sharp, density ? sharp.n : sharp.T);
    const auto changes = paired(own(rough, rough_records), own(sharp, sharp_records),
                                [](double x, double y) { return y / x - 1; });
    Claim c = row("narrows", density ? "density" : "temperature",
                  change_facts({b, a}, rough.sys.e, sharp.sys.e, wa, wb),
                  relative_change(wa, wb, changes), band, 3);
    c.replicas = changes;
    out.push_back(std::move(c));
  }
  return out;
}

namespace {

// The closed form's density on the MD bins' centres, for its transition's width.
std::vector<double> model_density_at(const models::ExactSolution& sol,
                                     const std::vector<double>& x) {
  std::vector<double> n;
  for (double xi : x) n.push_back(sol.at_position(xi).n);
  return n;
}

}  // namespace

Claim widening_claim(const ModelData& rough, const ModelData& sharp, const ModelData& fit) {
  const auto width = [](const ModelData& m, const std::vector<double>& x,
                        const std::vector<double>& n) {
    return length(rise_region(x, n, dilute_window(m.sys)));
  };
  const double wa = width(rough, rough.x, rough.n), wb = width(sharp, sharp.x, sharp.n);
  Claim c = row("widens", "", change_facts({}, rough.sys.e, sharp.sys.e, wa, wb),
                {wb / wa - 1, 0.0, true}, visible_change(kVisible, kInf, "Fig. 4(c, d)"), 3);
  // On the MD bins' centres: the same sampling as the MD's width.
  std::vector<double> bins;
  for (double x = 0.5; x < rough.sys.L_over_d(); x += 1.0) bins.push_back(x);
  const auto at = [&](const ModelData& m) {
    return through_c(m, fit, [&](const models::ExactSolution& sol) {
      return width(m, bins, model_density_at(sol, bins));
    });
  };
  c.replicas = paired(at(rough), at(sharp), [](double x, double y) { return y / x - 1; });
  c.through_c = true;
  return c;
}

Claim exchange_zero_claim(const MdResult& m, const std::string& stem) {
  const Estimate dil = window_largest_magnitude(m.x, m.E, m.E_err, dilute_window(m.sys));
  const double peak = *std::max_element(m.E.begin(), m.E.end());
  // No collision at all in the window is exact for this run; otherwise the blocking errors
  // must have converged.
  const bool exact = dil.value == 0 && dil.err == 0;
  return row("exchzero", stem, on_window(m, stem),
             {dil.value / peak, dil.err / peak, exact || all_bins_converged(m), averaged_t0(m)},
             {-kInf, 0.01, ToleranceSource::PaperFigure,
              "\"no energy exchange at all\" in the dilute region (Fig. 6): below a hundredth of "
              "the peak, under a line's width on the figure's linear axis",
              ""},
             2);
}

Claim exchange_peak_claim(const MdResult& m, const std::string& stem) {
  Observed o = observed(m, "exch_peak_x");
  o.value -= m.sys.x1_packed();
  const Window b = boundary_region(m);
  return row("exchpeak", stem, with_boundary(on_scenes({stem}), b), o, edge_band(m.sys, b), 3);
}

std::vector<Claim> temperature_shape_claims(const MdResult& md,
                                            const std::vector<runs::ReplicaRecord>& records,
                                            const std::string& md_stem) {
  const double xg = dilute_region_end(md);
  const Window near = dilute_window(md.sys), far{0.8 * xg, xg};
  const Estimate a = window_mean(md.x, md.T, md.T_err, near);
  const Estimate b = window_mean(md.x, md.T, md.T_err, far);
  ClaimFacts facts = on_window(md, md_stem);
  facts.far = far;
  Claim flat =
      row("flat", md_stem, std::move(facts),
          {b.value / a.value - 1, std::hypot(a.err / a.value, b.err / b.value) * b.value / a.value,
           all_bins_converged(md), averaged_t0(md)},
          visible_change(-kVisible, kVisible, "Figs. 4(b), 5(b, d)"), 3);
  flat.replicas = per_replica(md, records, [&](const runs::ReplicaProfile& p) {
    const double t0 = window_mean(md.x, p.T, md.T_err, near).value;
    return window_mean(md.x, p.T, md.T_err, far).value / t0 - 1;
  });
  return {flat};
}

Claim linear_claim(const MdResult& md, const ModelData& h, const ModelData& fit,
                   const std::string& h_stem) {
  const double xh = first_reaching(md.x, md.n, 0.5).value_or(md.sys.x1_packed());
  const double mid = interpolate(h.x, h.T, 0.5 * xh);
  Claim linear =
      row("linear", "", on_scenes({h_stem}), {mid, 0.0, true},
          {0.4, 0.6, ToleranceSource::PaperFigure,
           "\"an almost linear decrease over the entire diluted interval\" (Fig. 4(d), 5(b)): the "
           "straight line from 1 to 0 gives 0.5 halfway, within 0.1 of the axis, what the figure "
           "resolves of a curve's bend",
           ""},
          3);
  linear.replicas = through_c(
      h, fit, [&](const models::ExactSolution& sol) { return sol.at_position(0.5 * xh).T; });
  linear.through_c = true;
  return linear;
}

namespace {

// Where the MD density first reaches one half, interpolated between bin centres, with the error
// of the crossing from the bin error and the local slope (δx = σ_n / |dñ/dx̃|); NaN if never.
Estimate half_crossing(const std::vector<double>& x, const std::vector<double>& n,
                       const std::vector<double>& n_err) {
  for (std::size_t i = 1; i + 1 < x.size(); ++i)
    if (n[i] >= 0.5) {
      const double slope = (n[i + 1] - n[i - 1]) / (x[i + 1] - x[i - 1]);
      const double at = x[i - 1] + (0.5 - n[i - 1]) / (n[i] - n[i - 1]) * (x[i] - x[i - 1]);
      return {at, std::abs(slope) > 0 ? n_err[i] / std::abs(slope) : NAN};
    }
  return {NAN, NAN};
}

}  // namespace

Claim hybrid_density_claim(const MdResult& m, const std::vector<runs::ReplicaRecord>& records,
                           const std::string& stem) {
  const Estimate h = half_crossing(m.x, m.n, m.n_err);
  const double x1 = m.sys.x1_packed();
  const Window b = boundary_region(m);
  ClaimFacts facts = with_boundary(with_system(on_scenes({stem}), m.sys), b);
  facts.half_md = h.value;
  Claim c =
      row("hybrid", stem, std::move(facts),
          {x1 - h.value, h.err, all_bins_converged(m), averaged_t0(m)}, step_band(b, h.value), 3);
  c.replicas = per_replica(m, records, [&](const runs::ReplicaProfile& p) {
    return x1 - half_crossing(m.x, p.n, m.n_err).value;
  });
  return c;
}

Claim vanishing_claim(const ModelData& h, const ModelData& fit, const std::string& stem) {
  const double L = h.sys.L_over_d();
  const auto before_wall = [L](const models::ExactSolution& sol) {
    return sol.x_below_roundoff().value_or(L) - L;
  };
  const auto sol = model_at(h, h.meta.value("C", NAN));
  const double lnTL = h.meta.value("lnT_L", NAN);
  ClaimFacts facts = on_scenes({stem});
  facts.lnT_wall = lnTL;
  Claim c = row("vanish", "", std::move(facts), {sol ? before_wall(*sol) : NAN, 0.0, true},
                {-kInf, -1.0, ToleranceSource::PaperNumber,
                 "\"the heat flux vanishes already at some location before the right wall ... "
                 "The temperature becomes zero here\": a statement about a numerical integration, "
                 "judged in double precision, where zero is T below 2^-53, at least one diameter "
                 "before the wall",
                 ""},
                4);
  c.replicas = through_c(h, fit, before_wall);
  c.through_c = true;
  return c;
}

CProfile c_profile(const MdResult& md, const ModelData& fit) {
  CProfile p;
  p.fitted = fitted_C(fit).value;
  int nu = 0;
  for (double e : md.n_err) nu += e > 0;
  p.chi2_allowed = 1 + kClaimSigmas * std::sqrt(2.0 / nu);
  for (double lg = kLogCLow; lg <= kLogCHigh + 1e-9; lg += kLogCStep) {
    const auto sol = model_at(fit, std::pow(10.0, lg));
    double r = 0, chi2 = 0;
    for (std::size_t i = 0; i < md.x.size(); ++i) {
      const double a = std::max(md.x[i] - 0.5 * md.bin, 0.0);
      const double b = std::min(md.x[i] + 0.5 * md.bin, md.sys.L_over_d());
      const double d = (sol->mass_left_of(b) - sol->mass_left_of(a)) / (b - a) - md.n[i];
      r += d * d;
      if (md.n_err[i] > 0) chi2 += d * d / (md.n_err[i] * md.n_err[i]);
    }
    p.log10_C.push_back(lg);
    p.rms.push_back(std::sqrt(r / static_cast<double>(md.x.size())));
    p.chi2_reduced.push_back(chi2 / nu);
  }
  const auto at = [&](const std::vector<double>& v) {
    const auto k = std::min_element(v.begin(), v.end()) - v.begin();
    return std::pow(10.0, p.log10_C[static_cast<std::size_t>(k)]);
  };
  p.best_rms = at(p.rms);
  p.best_chi2 = at(p.chi2_reduced);
  p.least_chi2 = *std::min_element(p.chi2_reduced.begin(), p.chi2_reduced.end());
  for (std::size_t k = 0; k < p.log10_C.size(); ++k) {
    if (p.chi2_reduced[k] > p.chi2_allowed) continue;
    const double C = std::pow(10.0, p.log10_C[k]);
    p.lo = std::isnan(p.lo) ? C : std::min(p.lo, C);
    p.hi = std::isnan(p.hi) ? C : std::max(p.hi, C);
  }
  p.at_grid_end =
      p.lo <= std::pow(10.0, kLogCLow) * 1.0001 || p.hi >= std::pow(10.0, kLogCHigh) * 0.9999;
  return p;
}

double model_half_point(const models::ExactSolution& sol) {
  double lo = 0, hi = sol.problem().L;
  if (!(sol.at_position(hi).n >= 0.5)) return NAN;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (sol.at_position(mid).n < 0.5 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

Claim one_c_claim(const CProfile& a, const CProfile& b, const std::string& sa,
                  const std::string& sb, const std::vector<double>& other_fits,
                  std::pair<double, double> b_half, double b_half_md) {
  // The two intervals meet when the gap between them is not positive: log10(lo_b / hi_a) for b
  // above a, log10(lo_a / hi_b) for a above b; the larger of the two is the gap. An empty
  // interval gives NaN: no gap to judge.
  const double gap = std::max(std::log10(b.lo / a.hi), std::log10(a.lo / b.hi));
  const auto interval = [](const CProfile& p) {
    return CInterval{p.lo, p.hi, p.least_chi2, p.best_chi2, p.fitted};
  };
  ClaimFacts facts = on_scenes({sa, sb});
  facts.c_a = interval(a);
  facts.c_b = interval(b);
  facts.chi2_allowed = a.chi2_allowed;
  facts.other_fits = other_fits;
  facts.b_half = b_half;
  facts.b_half_md = b_half_md;
  Claim c = row(
      "onec", "", std::move(facts),
      {std::isnan(a.lo) || std::isnan(b.lo) ? NAN : gap, 0.0, !(a.at_grid_end || b.at_grid_end)},
      {-kInf, 0.0, ToleranceSource::PhysicalScale,
       "the MD density's own standard errors: a C is allowed on a scene when the model's density "
       "at it, averaged over the MD bins, lies within them (reduced chi-square at most 1 + 3 "
       "sqrt(2/bins)); one C serves both scenes when the two intervals meet",
       ""},
      3);
  if (std::isnan(a.lo) || std::isnan(b.lo))
    c.unsettled = Unsettled::NoCWithinErrors;
  else if (a.at_grid_end || b.at_grid_end)
    c.unsettled = Unsettled::CAtGridEnd;
  return c;
}

namespace {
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
    c.unsettled = Unsettled::FitAtBound;
  } else if (c.converged && !fitted_C(fit).converged) {
    // Why the profile's S is not converged, the convergence table says.
    c.converged = false;
    c.unsettled = Unsettled::CNotConverged;
    c.facts.fit_stem = stem_of(fit);
  }
  return c;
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

Settling settling(const Claim& c) {
  if (verdict(c) != Verdict::NotSettled || !std::isfinite(c.averaged_t0)) return {};
  if (!c.converged)
    return c.needed_t0 > c.averaged_t0 ? Settling{Settling::Kind::NeedsError, c.needed_t0}
                                       : Settling{};
  double D = kInf;
  for (double end : {c.lo, c.hi})
    if (std::isfinite(end) && std::abs(c.value - end) < kClaimSigmas * c.error)
      D = std::min(D, std::abs(c.value - end));
  if (!(D < kInf)) return {};
  if (D < kAtEnd * c.error) return {Settling::Kind::AtEnd};
  return {Settling::Kind::SettledBy,
          c.averaged_t0 * std::pow(kClaimSigmas * c.error / D, 1 / c.beta)};
}

std::vector<Claim> measure_claims(const nlohmann::json& plan, const DataLocation& where) {
  if (!plan.contains("claims") || !plan.at("claims").is_object())
    throw UsageError("check plan needs a \"claims\" object naming the data of each claim");
  const auto& cl = plan.at("claims");
  struct Scene {
    std::string stem;
    MdResult m;
    std::vector<runs::ReplicaRecord> records;
  };
  std::map<std::string, Scene> runs_by_stem;
  const auto md = [&](const std::string& s) -> const Scene& {
    if (!runs_by_stem.count(s)) {
      MdResult m = load_md(where.path(s));
      auto r = records_of(m);
      runs_by_stem.emplace(s, Scene{s, std::move(m), std::move(r)});
    }
    return runs_by_stem.at(s);
  };
  std::vector<Claim> out;
  // The claims about the steady state, one row per MD scene of the release's profiles.
  const auto steady = stems_at(cl, "steady_state");
  for (const auto& s : steady) {
    const Scene& r = md(s);
    out.push_back(one_rod_claim(r.records, s));
    out.back().averaged_t0 = averaged_t0(r.m);
  }
  for (const auto& s : stems_at(cl, "localised")) {
    const Scene& r = md(s);
    out.push_back(eq17_claim(r.m, s, observed_dilute_n(r.m)));
    attach_error_law(out.back(), where, s, "dilute_n");
    out.back().replicas = replica_numbers(r.m, r.records, "dilute_n");
  }
  for (const auto& s : steady) {
    const Scene& r = md(s);
    out.push_back(plateau_claim(r.m, s, observed_plateau_T(r.m)));
    attach_error_law(out.back(), where, s, "plateau_T");
    out.back().replicas = replica_numbers(r.m, r.records, "plateau_T");
  }
  {
    const std::string loss = stem_at(cl, "loss");
    const Scene& r = md(loss);
    out.push_back(energy_loss_claim(r.m, loss));
    attach_error_law(out.back(), where, loss, "plateau_T");
    for (double T : replica_numbers(r.m, r.records, "plateau_T"))
      out.back().replicas.push_back(1 - T);
  }
  const auto traces = stems_at(cl, "traces");
  if (traces.size() != 2)
    throw UsageError("check plan: \"claims\".\"traces\" needs two scenes (e rising)");
  for (const auto& s : traces) out.push_back(x_cm_bound_claim(md(s).m, s));
  out.push_back(x_cm_closer_claim(md(traces[0]).m, md(traces[1]).m, traces[0], traces[1]));
  {
    const auto w = stems_at(cl, "narrows");
    if (w.size() != 2)
      throw UsageError("check plan: \"claims\".\"narrows\" needs two MD scenes (e rising)");
    const Scene &a = md(w[0]), &b = md(w[1]);
    for (auto& c : narrowing_claims(a.m, b.m, a.records, b.records, w[0], w[1]))
      out.push_back(std::move(c));
  }
  const std::string c0 = stem_at(cl, "C", 0), c1 = stem_at(cl, "C", 1);
  const ModelData ca = load_model(where.path(c0)), cb = load_model(where.path(c1));
  {
    const auto w = stems_at(cl, "widens");
    if (w.size() != 2)
      throw UsageError("check plan: \"claims\".\"widens\" needs two model runs (e rising)");
    out.push_back(unless_c_settled(
        widening_claim(load_model(where.path(w[0])), load_model(where.path(w[1])), ca), ca));
  }
  for (const auto& s : steady) out.push_back(exchange_zero_claim(md(s).m, s));
  for (const auto& s : steady) {
    const Scene& r = md(s);
    out.push_back(exchange_peak_claim(r.m, s));
    for (double x : replica_numbers(r.m, r.records, "exch_peak_x"))
      out.back().replicas.push_back(x - r.m.sys.x1_packed());
  }
  for (const auto& s : steady)
    for (auto& c : temperature_shape_claims(md(s).m, md(s).records, s)) out.push_back(c);
  {
    const std::string tm = stem_at(cl, "temperature", 0), th = stem_at(cl, "temperature", 1);
    out.push_back(unless_c_settled(linear_claim(md(tm).m, load_model(where.path(th)), ca, th), ca));
  }
  for (const auto& s : stems_at(cl, "localised"))
    out.push_back(hybrid_density_claim(md(s).m, md(s).records, s));
  const ModelData vanishing = load_model(where.path(stem_at(cl, "vanishing")));
  out.push_back(unless_c_settled(vanishing_claim(vanishing, ca, stem_at(cl, "vanishing")), ca));
  {
    const std::string m0 = stem_at(cl, "C_md", 0), m1 = stem_at(cl, "C_md", 1);
    std::vector<double> fits;
    for (const auto& s : stems_at(cl, "C_other_fits"))
      fits.push_back(fitted_C(load_model(where.path(s))).value);
    const auto own = model_at(cb, fitted_C(cb).value), other = model_at(cb, fitted_C(ca).value);
    const MdResult& mb = md(m1).m;
    out.push_back(
        one_c_claim(c_profile(md(m0).m, ca), c_profile(mb, cb), m0, m1, fits,
                    {own ? model_half_point(*own) : NAN, other ? model_half_point(*other) : NAN},
                    half_crossing(mb.x, mb.n, mb.n_err).value));
  }
  for (auto& c : out)
    for (const auto& s : c.facts.stems) {
      const auto it = runs_by_stem.find(s);
      if (it == runs_by_stem.end()) continue;
      const auto& params = it->second.m.meta.at("params");
      if (!params.contains("init"))
        throw UsageError(it->second.m.path + ": meta.params has no init (the run's start)");
      c.starts.push_back(params.at("init").get<std::string>());
    }
  return out;
}

std::vector<ClaimVerdict> claim_verdicts(const std::vector<Claim>& rows) {
  std::vector<ClaimVerdict> out;
  for (const auto& c : rows) {
    auto it = std::find_if(out.begin(), out.end(),
                           [&](const ClaimVerdict& v) { return v.group == c.group; });
    if (it == out.end()) {
      out.push_back({c.group, Verdict::Confirmed, {}, {}, 0});
      it = out.end() - 1;
    }
    ++it->rows;
    const Verdict v = verdict(c);
    const std::string name = c.scene.empty() ? c.key : c.scene;
    if (v == Verdict::Disagrees) it->disagreeing.push_back(name);
    if (v == Verdict::NotSettled) it->unsettled.push_back(name);
    it->verdict = !it->disagreeing.empty() ? Verdict::Disagrees
                  : !it->unsettled.empty() ? Verdict::NotSettled
                                           : Verdict::Confirmed;
  }
  return out;
}

std::vector<OneCommuterScene> one_commuter_scenes(const DataLocation& where,
                                                  const std::vector<std::string>& md_scenes) {
  std::vector<OneCommuterScene> out;
  for (const auto& stem : md_scenes) {
    const MdResult m = load_md(where.path(stem));
    const auto records = records_of(m);
    OneCommuterScene o;
    o.stem = stem;
    o.one = runs::one_commuter(records, m.sys, m.bin * m.sys.d);
    o.high = runs::high_fraction(runs::gas_statistics(records));
    o.n = observed_dilute_n(m);
    o.T = observed_plateau_T(m);
    o.eq17_free_length = commuter_density(m.sys);
    o.centre_range = commuter_centre_density(m.sys);
    o.footnote27 = footnote27_temperature(m.sys);
    const auto all = replica_numbers(m, records, "dilute_n");
    if (!all.empty()) {
      const auto [a, b] = std::minmax_element(all.begin(), all.end());
      o.has_replicas = true;
      o.dilute_n_least = *a;
      o.dilute_n_largest = *b;
    }
    out.push_back(std::move(o));
  }
  return out;
}

}  // namespace knudsen::analysis
