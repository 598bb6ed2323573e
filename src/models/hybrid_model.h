#pragma once
// The localized-energy-exchange model of Sec. IV, Eqs. (16)–(17): one commuting particle at a
// plateau temperature in [0, x̃1) and N - 1 close-packed, immobile particles in (x̃1, L̃], with
// x̃1 = L̃ - (N - 1). The plateau is T0 (Eq. 16) or the corrected value of footnote 27.
#include <string>
#include <vector>

namespace knudsen::models {

enum class Plateau { Wall, Footnote, Leading };

Plateau parse_plateau(const std::string& name);  // "wall" | "footnote" | "leading"

// T̃ of the commuting particle: 1, [1 - (1-e)/2]^{2(N-1)}, or 1 - (N-1)(1-e).
double plateau_temperature(Plateau kind, long long N, double e);

struct HybridProfile {
  double x1 = 0, n_dilute = 0, T_plateau = 0, p = 0;
  std::vector<double> x, n, T;
};

// `points` samples; the jump at x̃1 appears as two samples there (its left and right values),
// the rest shared between the two plateaus in proportion to their lengths (at least 4 samples
// when there is a cluster).
HybridProfile hybrid_profile(long long N, double L, double T_plateau, int points);

}  // namespace knudsen::models
