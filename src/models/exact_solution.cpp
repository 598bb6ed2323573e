#include "models/exact_solution.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace knudsen::models {

double log_cosh(double y) {
  y = std::fabs(y);
  return y + std::log1p(std::exp(-2.0 * y)) - M_LN2;
}

double log_sinh(double y) {
  if (y < 1.0) return std::log(std::sinh(y));
  return y + std::log1p(-std::exp(-2.0 * y)) - M_LN2;
}

ExactSolution::ExactSolution(const HydroProblem& problem) : pb_(problem) {
  const double N = static_cast<double>(pb_.N);
  s_ = pb_.s();
  u_ = s_ * N / 2;
  lnT_L_ = -2.0 * log_cosh(u_);
  p_ = integral_T(N) / (pb_.L - pb_.excluded() * N);
}

double ExactSolution::T_L() const {
  return std::exp(lnT_L_);
}

double ExactSolution::Phi0() const {
  return s_ * p_ * std::tanh(u_);
}

double ExactSolution::integral_T(double m) const {
  const double N = static_cast<double>(pb_.N);
  if (m <= 0) return 0;
  const double TL = std::exp(lnT_L_);
  if (s_ == 0) return m;
  const double w = s_ * (N - m) / 2, y = s_ * m / 2;
  // cosh(u+w) sinh(y) / (s cosh²u): the factors grow like e^{u+w}, e^{y}, e^{2u} with
  // u + w + y = 2u, so the quotient is O(N) however large u is; combine them as logarithms.
  const double ln_sinh_over_s = y < 1.0 ? std::log(std::sinh(y) / s_) : log_sinh(y) - std::log(s_);
  return m * TL / 2 + std::exp(log_cosh(u_ + w) - 2.0 * log_cosh(u_) + ln_sinh_over_s);
}

ProfilePoint ExactSolution::at_mass(double m) const {
  const double N = static_cast<double>(pb_.N);
  m = std::clamp(m, 0.0, N);
  const double w = s_ * (N - m) / 2;
  ProfilePoint pt;
  pt.m = m;
  pt.lnT = 2.0 * (log_cosh(w) - log_cosh(u_));
  pt.T = std::exp(pt.lnT);
  pt.x = pb_.excluded() * m + integral_T(m) / p_;
  // n = 1/(b + T/p): exact at close packing (vdw) and overflowing only in the ideal gas.
  pt.n = 1.0 / (pb_.excluded() + std::exp(pt.lnT - std::log(p_)));
  pt.Phi = w == 0 ? 0.0 : s_ * p_ * std::exp(log_sinh(w) - log_cosh(u_));
  if (pb_.model == Model::Vdw) {
    // κ = (p + T)/√T.
    pt.ln_kappa = std::log(p_ + pt.T) - pt.lnT / 2;
  } else {
    pt.ln_kappa = pt.lnT / 2;
  }
  pt.kappa = std::exp(pt.ln_kappa);
  return pt;
}

ProfilePoint ExactSolution::at_position(double x) const {
  const double N = static_cast<double>(pb_.N);
  x = std::clamp(x, 0.0, pb_.L);
  // Safeguarded Newton on x(m) = x: dx/dm = 1/n > 0, so the bracket [lo, hi] always holds the
  // root and a step that leaves it is replaced by bisection.
  double lo = 0, hi = N, m = N * x / pb_.L;
  for (int it = 0; it < 200; ++it) {
    const ProfilePoint pt = at_mass(m);
    const double f = pt.x - x;
    if (f == 0) return pt;
    (f < 0 ? lo : hi) = m;
    double next = m - f * pt.n;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::fabs(next - m) <= 1e-15 * std::max(1.0, N) || hi - lo <= 1e-15 * std::max(1.0, N))
      return at_mass(next);
    m = next;
  }
  return at_mass(m);
}

double ExactSolution::mass_at_lnT(double lnT) const {
  // cosh w = exp(lnT/2 + ln cosh u); w = acosh(z) = ln z + ln(1 + sqrt(1 - z⁻²)).
  const double N = static_cast<double>(pb_.N);
  if (s_ == 0) return 0;
  const double lnz = std::max(0.0, lnT / 2 + log_cosh(u_));
  const double w = lnz + std::log1p(std::sqrt(-std::expm1(-2.0 * lnz)));
  return std::clamp(N - 2.0 * w / s_, 0.0, N);
}

std::optional<double> ExactSolution::x_below_roundoff() const {
  const double ln_roundoff = std::log(std::numeric_limits<double>::epsilon() / 2);
  if (lnT_L_ >= ln_roundoff) return std::nullopt;
  return at_mass(mass_at_lnT(ln_roundoff)).x;
}

}  // namespace knudsen::models
