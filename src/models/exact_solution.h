#pragma once
// The closed-form solution of the boundary-value problem (9)–(11) (derivation in
// paper/exact_solution.tex). With s = sqrt(2Cε), u = sN/2, and the number of particles m to the
// left of a point as the coordinate, w = s(N - m)/2:
//   T̃(m) = cosh²w / cosh²u,          T̃_L = sech²u   (the right wall, independent of p̃ and L)
//   Φ̃(m) = s p̃ sinh w / cosh u
//   x̃(m) = b m + I(m)/p̃,   I(m) = ∫₀^m T̃ = m T̃_L/2 + cosh(u+w) sinh(sm/2) / (s cosh²u)
//   p̃    = I(N)/(L̃ - bN) = (tanh u / s + N T̃_L/2)/(L̃ - bN)
// with b = 1 (vdw) or 0 (ideal). Everything is evaluated through logarithms of cosh and sinh, so
// sN of many thousands (T̃_L far below the smallest double) costs nothing in accuracy.
#include <optional>

#include "models/hydro_model.h"

namespace knudsen::models {

// One point of a steady-state profile. lnT and ln_kappa stay finite where T̃ underflows.
struct ProfilePoint {
  double x = 0, m = 0, n = 0, T = 0, lnT = 0, Phi = 0, kappa = 0, ln_kappa = 0;
};

class ExactSolution {
 public:
  explicit ExactSolution(const HydroProblem& problem);

  ProfilePoint at_mass(double m) const;      // m in [0, N]
  ProfilePoint at_position(double x) const;  // x in [0, L̃], by inverting the monotone x(m)
  double mass_left_of(double x) const { return at_position(x).m; }

  const HydroProblem& problem() const { return pb_; }
  double p() const { return p_; }
  double n0() const { return density(pb_.model, p_, 1.0); }
  double Phi0() const;
  double lnT_L() const { return lnT_L_; }
  double T_L() const;
  // Where T̃ falls below the unit roundoff 2^-53, i.e. where a double-precision integration in
  // x̃ can no longer tell T̃ from 0; nullopt if T̃_L is above it. The paper's x̃1 is this point.
  std::optional<double> x_below_roundoff() const;
  // Mass coordinate where T̃ = exp(lnT), for lnT in [lnT_L, 0].
  double mass_at_lnT(double lnT) const;

 private:
  double integral_T(double m) const;  // I(m)

  HydroProblem pb_;
  double s_ = 0, u_ = 0, lnT_L_ = 0, p_ = 0;
};

// ln cosh y and ln(sinh y), y >= 0, without overflow.
double log_cosh(double y);
double log_sinh(double y);

}  // namespace knudsen::models
