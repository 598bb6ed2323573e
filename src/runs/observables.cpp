#include "runs/observables.h"

namespace knudsen::runs {

Window dilute_window(const engine::System& s) {
  return {2.0 * s.d, 0.1 * (s.L - (s.N - 1) * s.d)};
}

Window dilute_window_in_d(const engine::System& s) {
  const Window w = dilute_window(s);
  return {w.lo / s.d, w.hi / s.d};
}

const std::vector<Observable>& observables() {
  static const std::vector<Observable> list = {
      {"dilute-n", "mean density in the dilute region (relative error)"},
      {"plateau-T", "temperature in the dilute region, in T0 (absolute error)"},
      {"profile-n", "largest n(x) (largest error of n(x), relative to it)"},
  };
  return list;
}

std::vector<std::string> observable_names() {
  std::vector<std::string> names;
  for (const auto& o : observables()) names.push_back(o.name);
  return names;
}

BinGeometry bin_geometry(const observers::ExactProfile& p) {
  BinGeometry g;
  for (int k = 0; k < p.bins(); ++k) {
    g.width.push_back(p.bin_size(k));
    g.x.push_back(p.bin_lo(k) + 0.5 * g.width.back());
  }
  return g;
}

}  // namespace knudsen::runs
