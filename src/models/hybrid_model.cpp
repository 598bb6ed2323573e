#include "models/hybrid_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace knudsen::models {

Plateau parse_plateau(const std::string& name) {
  if (name == "wall") return Plateau::Wall;
  if (name == "footnote") return Plateau::Footnote;
  if (name == "leading") return Plateau::Leading;
  throw std::invalid_argument("unknown plateau " + name);
}

double plateau_temperature(Plateau kind, long long N, double e) {
  const double k = static_cast<double>(N - 1);
  switch (kind) {
    case Plateau::Wall:
      return 1.0;
    // 2(N-1) collisions, each keeping the fraction 1 - (1-e)/2 of the velocity; log1p keeps
    // the product accurate for e near 1.
    case Plateau::Footnote:
      return std::exp(2.0 * k * std::log1p(-(1.0 - e) / 2));
    case Plateau::Leading:
      return 1.0 - k * (1.0 - e);
  }
  return 1.0;
}

HybridProfile hybrid_profile(long long N, double L, double T_plateau, int points) {
  HybridProfile h;
  h.x1 = L - static_cast<double>(N - 1);
  h.n_dilute = 1.0 / h.x1;
  h.T_plateau = T_plateau;
  // Eq. (9) in the dilute part: one particle in the free length x̃1 - 1.
  h.p = h.x1 > 1 ? T_plateau / (h.x1 - 1) : INFINITY;
  auto add = [&](double x, bool cluster) {
    h.x.push_back(x);
    h.n.push_back(cluster ? 1.0 : h.n_dilute);
    h.T.push_back(cluster ? 0.0 : T_plateau);
  };
  // With a cluster both plateaus need their two ends, hence at least 4 samples.
  const bool has_cluster = N > 1;
  if (has_cluster) points = std::max(points, 4);
  const int left = has_cluster
                       ? std::clamp(static_cast<int>(std::lround(points * h.x1 / L)), 2, points - 2)
                       : points;
  for (int i = 0; i < left; ++i) add(left == 1 ? 0.0 : h.x1 * i / (left - 1), false);
  if (has_cluster) {
    const int right = points - left;
    for (int i = 0; i < right; ++i) add(h.x1 + (L - h.x1) * i / (right - 1), true);
  }
  return h;
}

}  // namespace knudsen::models
