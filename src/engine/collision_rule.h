#pragma once
// The two-body rule of the paper, Eqs. (1)-(2): momentum is conserved and the relative velocity
// is reversed and scaled by e. With u = v1 - v2 the kinetic energy lost is (1 - e^2) u^2 / 4.
namespace knudsen::engine {

struct PairVelocities {
  double left, right;
};

// The rule's coefficients for one e: a = (1 - e)/2, b = (1 + e)/2 and the loss (1 - e^2)/4, made
// once for an event loop, whose e is fixed. Each is the expression Eqs. (1)-(2) evaluate, so a
// collision's velocities have the bits of the formula.
struct Restitution {
  constexpr explicit Restitution(double e)
      : a(0.5 * (1.0 - e)), b(0.5 * (1.0 + e)), loss(0.25 * (1.0 - e * e)) {}
  PairVelocities collide(double v1, double v2) const { return {a * v1 + b * v2, b * v1 + a * v2}; }
  double energy_loss(double v1, double v2) const {
    const double u = v1 - v2;
    return loss * u * u;
  }
  double a, b, loss;
};

inline PairVelocities collide(double v1, double v2, double e) {
  return Restitution(e).collide(v1, v2);
}

inline double collision_energy_loss(double v1, double v2, double e) {
  return Restitution(e).energy_loss(v1, v2);
}

}  // namespace knudsen::engine
