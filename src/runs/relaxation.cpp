#include "runs/relaxation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "common/error.h"
#include "runs/standard_error.h"
#include "runs/summaries.h"

namespace knudsen::runs {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The mean of exp(-(t / tau)^beta) over [a, b], by Simpson's rule on 64 panels (exact enough
// against window errors of a percent or more; for beta = 1 it is checked against the closed form
// by the tests).
double window_mean_of_decay(double a, double b, double tau, double beta) {
  constexpr int kPanels = 64;
  const double h = (b - a) / kPanels;
  double sum = 0;
  for (int i = 0; i <= kPanels; ++i) {
    const double t = a + i * h, y = std::exp(-std::pow(t / tau, beta));
    sum += (i == 0 || i == kPanels ? 1 : i % 2 ? 4 : 2) * y;
  }
  return sum / (3 * kPanels);
}

struct LinearFit {
  double y_inf = 0, amplitude = 0, amplitude_err = kNaN, chi2 = 0;
};

// Weighted least squares of y = y_inf + A g over the windows at one (tau, beta), centred on the
// weighted means (two passes): a window whose replicas agree to round-off (the first, from a
// start every replica shares) carries a weight far above the others', and the uncentred normal
// equations would lose A to cancellation.
LinearFit linear_fit(const std::vector<RelaxationWindow>& w, double tau, double beta) {
  std::vector<double> g(w.size()), wt(w.size());
  double W = 0, gm = 0, ym = 0;
  for (std::size_t k = 0; k < w.size(); ++k) {
    g[k] = window_mean_of_decay(w[k].t_lo, w[k].t_hi, tau, beta);
    wt[k] = 1 / (w[k].error * w[k].error);
    W += wt[k];
  }
  for (std::size_t k = 0; k < w.size(); ++k) gm += wt[k] / W * g[k], ym += wt[k] / W * w[k].mean;
  double sgg = 0, sgy = 0, sg2 = 0;
  for (std::size_t k = 0; k < w.size(); ++k) {
    sgg += wt[k] * (g[k] - gm) * (g[k] - gm);
    sgy += wt[k] * (g[k] - gm) * (w[k].mean - ym);
    sg2 += wt[k] * g[k] * g[k];
  }
  LinearFit f;
  if (sgg > 1e-14 * sg2 && sgg > 0) {
    f.amplitude = sgy / sgg;
    f.amplitude_err = 1 / std::sqrt(sgg);
  }  // else the decay is flat over the windows: only the mean is determined
  f.y_inf = ym - f.amplitude * gm;
  for (std::size_t k = 0; k < w.size(); ++k) {
    const double r = w[k].mean - f.y_inf - f.amplitude * g[k];
    f.chi2 += wt[k] * r * r;
  }
  return f;
}

}  // namespace

std::vector<RelaxationWindow> relaxation_windows(const std::vector<ReplicaRecord>& records,
                                                 const engine::System& s, double bin,
                                                 const std::string& name) {
  if (records.size() < 2)
    throw UsageError("relaxation needs at least 2 independent replicas (got " +
                     std::to_string(records.size()) + ")");
  const int B = static_cast<int>(records.front().series.window_time.size());
  const double tb = records.front().batch_length;
  for (const auto& r : records)
    if (static_cast<int>(r.series.window_time.size()) != B || r.batch_length != tb)
      throw UsageError("relaxation needs replicas of one batch length and count (replica " +
                       std::to_string(r.index) + " differs)");
  std::vector<RelaxationWindow> out;
  for (int lo = 0, hi = 1; lo < B; lo = hi, hi = std::min(2 * hi, B)) {
    RelaxationWindow w;
    w.t_lo = lo * tb;
    w.t_hi = hi * tb;
    std::vector<double> v;
    for (const auto& r : replica_values(records, s, bin, name, hi, lo))
      if (std::isfinite(r.value)) v.push_back(r.value);
    w.replicas = static_cast<int>(v.size());
    for (double x : v) w.mean += x / w.replicas;
    w.error = standard_error(v);
    if (w.replicas == 0) w.mean = kNaN;
    out.push_back(w);
  }
  return out;
}

RelaxationFit fit_relaxation(const std::vector<RelaxationWindow>& all, double batch, double run) {
  double scale = 0;
  for (const auto& x : all)
    if (std::isfinite(x.mean)) scale = std::max(scale, std::abs(x.mean));
  // Replicas that all start alike can agree to round-off in the first windows (S of a packed
  // cluster before anything has moved): such a window has no error to weigh it by and is left
  // out, like one without an error at all.
  std::vector<RelaxationWindow> w;
  for (const auto& x : all)
    if (std::isfinite(x.mean) && std::isfinite(x.error) && x.error > 1e-9 * scale) w.push_back(x);
  RelaxationFit f;
  f.dof = static_cast<int>(w.size()) - 4;
  if (f.dof < 1) {
    f.unfittable = true;
    f.transient_needed = std::numeric_limits<double>::quiet_NaN();
    return f;
  }
  // The grid: tau log-spaced from a tenth of a batch to ten run lengths, beta from 1/2 to 4
  // (below 1/2 the time to exp(-5) runs to hundreds of tau on no evidence but a flat chi^2).
  constexpr int kTaus = 200, kBetas = 19;
  const double lo = std::log(0.1 * batch), hi = std::log(10 * run);
  auto tau_at = [&](int k) { return std::exp(lo + (hi - lo) * k / (kTaus - 1)); };
  auto beta_at = [](int m) { return std::pow(8.0, static_cast<double>(m) / (kBetas - 1)) / 2; };
  std::vector<double> chi2(kTaus * kBetas);
  int best = 0;
  for (int m = 0; m < kBetas; ++m)
    for (int k = 0; k < kTaus; ++k) {
      chi2[m * kTaus + k] = linear_fit(w, tau_at(k), beta_at(m)).chi2;
      if (chi2[m * kTaus + k] < chi2[best]) best = m * kTaus + k;
    }
  // A finer grid around the best point (a tenth of the coarse steps) resolves narrow intervals.
  const int bk = best % kTaus, bm = best / kTaus;
  const double step_tau = (hi - lo) / (kTaus - 1), step_beta = std::log(8.0) / (kBetas - 1);
  constexpr int kFine = 21;
  std::vector<std::array<double, 3>> fine;  // tau, beta, chi2
  double best_chi2 = chi2[best], best_tau = tau_at(bk), best_beta = beta_at(bm);
  for (int a = -kFine; a <= kFine; ++a)
    for (int b = -kFine; b <= kFine; ++b) {
      const double t = std::exp(std::log(tau_at(bk)) + a * step_tau / 10),
                   be = std::exp(std::log(beta_at(bm)) + b * step_beta / 10);
      const double c = linear_fit(w, t, be).chi2;
      fine.push_back({t, be, c});
      if (c < best_chi2) best_chi2 = c, best_tau = t, best_beta = be;
    }
  const LinearFit at = linear_fit(w, best_tau, best_beta);
  f.tau = best_tau;
  f.beta = best_beta;
  f.y_inf = at.y_inf;
  f.amplitude = at.amplitude;
  f.amplitude_err = at.amplitude_err;
  f.chi2 = at.chi2;
  // The region: every grid point, coarse or fine, with chi^2 within the limit (two standard
  // errors, Birge-scaled).
  const double limit = best_chi2 + kRegionChi2 * std::max(1.0, best_chi2 / f.dof);
  auto relax_time = [](double t, double be) { return t * std::pow(kTransientTaus, 1 / be); };
  f.tau_lo = f.tau_hi = f.tau;
  f.relax_lo = f.relax_hi = relax_time(f.tau, f.beta);
  bool at_top = false;
  auto include = [&](double t, double be) {
    f.tau_lo = std::min(f.tau_lo, t), f.tau_hi = std::max(f.tau_hi, t);
    f.relax_lo = std::min(f.relax_lo, relax_time(t, be));
    f.relax_hi = std::max(f.relax_hi, relax_time(t, be));
  };
  for (int m = 0; m < kBetas; ++m)
    for (int k = 0; k < kTaus; ++k)
      if (chi2[m * kTaus + k] <= limit) {
        include(tau_at(k), beta_at(m));
        at_top = at_top || k == kTaus - 1;
      }
  for (const auto& [t, be, c] : fine)
    if (c <= limit) include(t, be);
  // Never narrower than the fine grid's own step about the best point.
  const double dt = std::exp(step_tau / 10), db = std::exp(step_beta / 10);
  include(f.tau * dt, f.beta / db);
  include(f.tau / dt, f.beta * db);
  const bool significant =
      std::isfinite(at.amplitude_err) && std::abs(at.amplitude) >= kSignificant * at.amplitude_err;
  if (!significant) {
    f.relaxed_at_once = true;
    f.transient_needed = w.front().t_hi;
  } else if (at_top) {
    f.not_relaxed = true;
    f.transient_needed = std::numeric_limits<double>::infinity();
  } else {
    f.resolved = true;
    f.transient_needed = f.relax_hi;
  }
  return f;
}

double fitted_window_mean(const RelaxationFit& f, const RelaxationWindow& w) {
  return f.y_inf + f.amplitude * window_mean_of_decay(w.t_lo, w.t_hi, f.tau, f.beta);
}

Relaxation relaxation(const std::vector<ReplicaRecord>& records, const engine::System& s,
                      double bin, const std::string& name) {
  Relaxation r;
  r.observable = name;
  r.windows = relaxation_windows(records, s, bin, name);
  const double tb = records.front().batch_length;
  r.fit = fit_relaxation(r.windows, tb, tb * records.front().series.window_time.size());
  return r;
}

}  // namespace knudsen::runs
