#include "analysis/measures.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace knudsen::analysis {

double commuter_density(const System& s) {
  return 1.0 / s.x1_packed();
}

double commuter_centre_density(const System& s) {
  return 1.0 / (s.L_over_d() - s.N);
}

double footnote27_temperature(const System& s) {
  return std::pow(1.0 - (1.0 - s.e) / 2.0, 2.0 * (s.N - 1));
}

double footnote27_ambiguity(const System& s) {
  const double a = footnote27_temperature(s);
  return std::abs(a - (1.0 + a * a) / 2.0);
}

Estimate window_mean(const std::vector<double>& x, const std::vector<double>& v,
                     const std::vector<double>& err, Window w) {
  double sum = 0, worst = 0;
  int k = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!w.contains(x[i]) || !std::isfinite(v[i])) continue;
    sum += v[i];
    worst =
        std::max(worst, std::isfinite(err[i]) ? err[i] : std::numeric_limits<double>::infinity());
    ++k;
  }
  if (k == 0)
    return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()};
  return {sum / k, worst};
}

Estimate window_largest_magnitude(const std::vector<double>& x, const std::vector<double>& v,
                                  const std::vector<double>& err, Window w) {
  Estimate r;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (w.contains(x[i])) {
      r.value = std::max(r.value, std::abs(v[i]));
      r.err = std::max(r.err, err[i]);
    }
  return r;
}

Estimate md_mass(const MdResult& m) {
  Estimate r;
  for (std::size_t i = 0; i < m.n.size(); ++i) {
    r.value += m.n[i] * m.bin;
    r.err += m.n_err[i] * m.bin;
  }
  return r;
}

namespace {

// Trapezoid rule of f over the samples with x in [0, b], the last interval cut at b.
double trapezoid_to(const std::vector<double>& x, const std::vector<double>& f, double b) {
  double s = 0;
  for (std::size_t i = 1; i < x.size() && x[i - 1] < b; ++i) {
    const double hi = std::min(x[i], b);
    const double fhi = x[i] > b ? interpolate(x, f, b) : f[i];
    s += 0.5 * (f[i - 1] + fhi) * (hi - x[i - 1]);
  }
  return s;
}

}  // namespace

double model_mass(const ModelData& m) {
  return trapezoid_to(m.x, m.n, m.x.back());
}

double model_spread(const ModelData& m) {
  std::vector<double> excess(m.n.size());
  const double nk = commuter_density(m.sys);
  for (std::size_t i = 0; i < m.n.size(); ++i) excess[i] = m.n[i] - nk;
  return trapezoid_to(m.x, excess, m.sys.x1_packed());
}

std::optional<double> first_reaching(const std::vector<double>& x, const std::vector<double>& n,
                                     double level) {
  for (std::size_t i = 0; i < x.size(); ++i)
    if (n[i] >= level) return x[i];
  return std::nullopt;
}

namespace {

// Where v, scanning from the first sample, first reaches `level` from the side of v[0]
// (upwards when `rising`), linearly interpolated between samples; NaN if it never does.
double first_crossing(const std::vector<double>& x, const std::vector<double>& v, double level,
                      bool rising) {
  for (std::size_t i = 1; i < x.size(); ++i) {
    if (rising ? v[i] < level : v[i] > level) continue;
    const double a = v[i - 1], b = v[i];
    if (b == a) return x[i];
    return x[i - 1] + std::clamp((level - a) / (b - a), 0.0, 1.0) * (x[i] - x[i - 1]);
  }
  return std::numeric_limits<double>::quiet_NaN();
}

// The region between the 10 % and 90 % levels of v's change from its mean over `start` to its
// extreme beyond (its largest value when rising, its least when falling), in scanning order.
Window change_region(const std::vector<double>& x, const std::vector<double>& v, Window start,
                     bool rising) {
  const double from = window_mean(x, v, std::vector<double>(v.size(), 0.0), start).value;
  const auto ext =
      rising ? std::max_element(v.begin(), v.end()) : std::min_element(v.begin(), v.end());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // A change within round-off of the start is no change.
  const double span = v.empty() ? 0.0 : *ext - from;
  if (!std::isfinite(from) || !(std::abs(span) > 1e-9 * std::abs(from)) ||
      (rising ? span < 0 : span > 0))
    return {nan, nan};
  return {first_crossing(x, v, from + 0.1 * span, rising),
          first_crossing(x, v, from + 0.9 * span, rising)};
}

}  // namespace

Window rise_region(const std::vector<double>& x, const std::vector<double>& n, Window dilute) {
  return change_region(x, n, dilute, true);
}

Window fall_region(const std::vector<double>& x, const std::vector<double>& T, Window dilute) {
  return change_region(x, T, dilute, false);
}

Window boundary_region(const MdResult& m) {
  return rise_region(m.x, m.n, dilute_window(m.sys));
}

double argmax_position(const std::vector<double>& x, const std::vector<double>& v) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < v.size(); ++i)
    if (v[i] > v[best]) best = i;
  return x.empty() ? std::numeric_limits<double>::quiet_NaN() : x[best];
}

double max_x_cm(const MdResult& m) {
  double r = -std::numeric_limits<double>::infinity();
  for (double v : m.trace_x_cm) r = std::max(r, v);
  return r;
}

double x_cm_bound(const System& s) {
  return s.L_over_d() - (s.N - 1) / 2.0;
}

double interpolate(const std::vector<double>& x, const std::vector<double>& v, double xq) {
  if (xq <= x.front()) return v.front();
  if (xq >= x.back()) return v.back();
  const std::size_t i =
      static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), xq) - x.begin());
  const double w = (xq - x[i - 1]) / (x[i] - x[i - 1]);
  return v[i - 1] + w * (v[i] - v[i - 1]);
}

Estimate md_summary(const runs::MdResult& m, const std::string& name) {
  const auto* o = m.meta.contains("observables") && m.meta.at("observables").contains(name)
                      ? &m.meta.at("observables").at(name)
                      : nullptr;
  if (!o) {
    Estimate e;
    e.value = e.err = NAN;
    if (name == "dilute_n") e = window_mean(m.x, m.n, m.n_err, dilute_window(m.sys));
    if (name == "plateau_T") e = window_mean(m.x, m.T, m.T_err, dilute_window(m.sys));
    e.converged = false;
    e.why = "the result has no summary " + name + " (an older build)";
    return e;
  }
  auto number = [&](const char* k) {
    return o->contains(k) && o->at(k).is_number() ? o->at(k).get<double>() : NAN;
  };
  Estimate e;
  e.value = number("value");
  e.err = number("error");
  e.converged = o->value("converged", false);
  e.why = o->value("not_converged_because", std::string());
  return e;
}

Estimate fitted_C(const ModelData& h) {
  Estimate e;
  e.value = h.meta.value("C", NAN);
  const auto* f =
      h.meta.contains("fit") && h.meta.at("fit").is_object() ? &h.meta.at("fit") : nullptr;
  if (!f) {
    e.err = NAN;
    e.converged = false;
    e.why = h.path + " has no fit of C";
    return e;
  }
  e.err = f->contains("C_err") && f->at("C_err").is_number() ? f->at("C_err").get<double>() : NAN;
  e.converged = f->value("converged", false);
  e.why = f->value("not_converged_because", std::string(e.converged ? "" : "no verdict on C"));
  return e;
}

}  // namespace knudsen::analysis
