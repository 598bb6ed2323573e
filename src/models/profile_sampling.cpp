#include "models/profile_sampling.h"

#include <algorithm>
#include <cmath>

namespace knudsen::models {

std::vector<double> arclength_positions(const std::function<std::pair<double, double>(double)>& f,
                                        double L, int points) {
  // A fine uniform grid resolves the curve; the samples interpolate its cumulative arc length.
  const int fine = std::max(4 * points, 4000);
  std::vector<double> x(fine + 1), n(fine + 1), T(fine + 1), arc(fine + 1, 0.0);
  double n_max = 0;
  for (int i = 0; i <= fine; ++i) {
    x[i] = L * i / fine;
    std::tie(n[i], T[i]) = f(x[i]);
    if (std::isfinite(n[i])) n_max = std::max(n_max, std::fabs(n[i]));
  }
  if (n_max == 0) n_max = 1;
  for (int i = 1; i <= fine; ++i) {
    const double dn = std::isfinite(n[i] - n[i - 1]) ? (n[i] - n[i - 1]) / n_max : 0.0;
    arc[i] = arc[i - 1] + std::hypot(1.0 / fine, dn, T[i] - T[i - 1]);
  }
  std::vector<double> out(points);
  size_t j = 0;
  for (int k = 0; k < points; ++k) {
    const double target = points == 1 ? 0.0 : arc.back() * k / (points - 1);
    while (j + 1 < arc.size() - 1 && arc[j + 1] < target) ++j;
    const double span = arc[j + 1] - arc[j];
    const double t = span > 0 ? std::clamp((target - arc[j]) / span, 0.0, 1.0) : 0.0;
    out[k] = x[j] + t * (x[j + 1] - x[j]);
  }
  out.front() = 0;
  out.back() = L;
  return out;
}

std::vector<ProfilePoint> sample_profile(const std::function<ProfilePoint(double)>& at, double L,
                                         int points) {
  const auto xs = arclength_positions(
      [&](double x) {
        const ProfilePoint pt = at(x);
        return std::make_pair(pt.n, pt.T);
      },
      L, points);
  std::vector<ProfilePoint> out;
  out.reserve(xs.size());
  for (double x : xs) out.push_back(at(x));
  return out;
}

}  // namespace knudsen::models
