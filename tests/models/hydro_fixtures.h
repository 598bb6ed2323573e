#pragma once
// Problems shared by the continuum tests, and the max-norm distance of two solutions.
#include <algorithm>
#include <cmath>

#include "models/exact_solution.h"
#include "models/profile_sampling.h"

namespace knudsen::test {

inline models::HydroProblem problem(long long N, double L, double e, double C,
                                    models::Model m = models::Model::Vdw) {
  models::HydroProblem pb;
  pb.model = m;
  pb.N = N;
  pb.L = L;
  pb.epsilon = models::epsilon_of(e);
  pb.C = C;
  return pb;
}

struct MaxError {
  double T = 0, n = 0;
};

// Max-norm differences in T̃ and ñ (relative where ñ > 1, as in the ideal gas) at 300 positions
// placed by the exact profile's arc length.
template <class Solution>
MaxError max_error(const models::ExactSolution& exact, const Solution& other) {
  const double L = exact.problem().L;
  MaxError err;
  for (double x : models::arclength_positions(
           [&](double x) {
             const auto pt = exact.at_position(x);
             return std::make_pair(pt.n, pt.T);
           },
           L, 300)) {
    const auto a = exact.at_position(x), b = other.at_position(x);
    err.T = std::max(err.T, std::fabs(a.T - b.T));
    err.n = std::max(err.n, std::fabs(a.n - b.n) / std::max(1.0, a.n));
  }
  return err;
}

}  // namespace knudsen::test
