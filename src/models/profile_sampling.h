#pragma once
// Where to put the --points samples of a profile: equidistributed in the arc length of the curve
// (x̃/L̃, ñ/max ñ, T̃), so that points crowd where the density or temperature changes fast while
// the x̃ term alone keeps at least a third of them spread evenly along the tube.
#include <functional>
#include <utility>
#include <vector>

#include "models/exact_solution.h"

namespace knudsen::models {

// `f(x)` returns (ñ, T̃). Returns `points` positions in [0, L], increasing, ends included.
std::vector<double> arclength_positions(const std::function<std::pair<double, double>(double)>& f,
                                        double L, int points);

// The profile of `at(x)` at arclength_positions of its (ñ, T̃).
std::vector<ProfilePoint> sample_profile(const std::function<ProfilePoint(double)>& at, double L,
                                         int points);

}  // namespace knudsen::models
