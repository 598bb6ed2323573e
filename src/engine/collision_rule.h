#pragma once
// The two-body rule of the paper, Eqs. (1)-(2): momentum is conserved and the relative velocity
// is reversed and scaled by e. With u = v1 - v2 the kinetic energy lost is (1 - e^2) u^2 / 4.
namespace knudsen::engine {

struct PairVelocities {
  double left, right;
};

inline PairVelocities collide(double v1, double v2, double e) {
  const double a = 0.5 * (1.0 - e), b = 0.5 * (1.0 + e);
  return {a * v1 + b * v2, b * v1 + a * v2};
}

inline double collision_energy_loss(double v1, double v2, double e) {
  const double u = v1 - v2;
  return 0.25 * (1.0 - e * e) * u * u;
}

}  // namespace knudsen::engine
