#pragma once
// The paper's numerical method for Eqs. (13)–(14): for a trial ñ(0) (equivalently p̃), shoot on
// Φ̃(0) with an adaptive Runge–Kutta integrator (GSL odeiv2, rk8pd) until Φ̃(L̃) = 0, then find
// p̃ so that ∫ñ dx̃ = N; both roots by GSL's Brent solver. Beyond a point x̃1 where the computed
// T̃ or Φ̃ reaches zero before the wall, the heat flux is frozen at 0, as in the paper.
#include <memory>
#include <optional>
#include <vector>

#include "models/exact_solution.h"
#include "models/hydro_model.h"

namespace knudsen::models {

struct ShootingOptions {
  double rtol = 1e-10;  // relative (and scaled absolute) tolerance of the integrator
};

struct SolverWork {
  long long steps = 0;                 // accepted integrator steps, all trajectories
  long long function_evaluations = 0;  // right-hand-side evaluations
  long long outer_iterations = 0;      // root finding on p̃
  long long inner_iterations = 0;      // root finding on Φ̃(0), summed
  double cpu_seconds = 0;
};

enum class StopReason { Wall, TemperatureZero, FluxZero };

class ShootingSolution {
 public:
  ShootingSolution(const HydroProblem& problem, const ShootingOptions& options);
  ~ShootingSolution();
  ShootingSolution(ShootingSolution&&) noexcept;

  ProfilePoint at_position(double x) const;
  double p() const { return p_; }
  double n0() const { return density(pb_.model, p_, 1.0); }
  double Phi0() const { return Phi0_; }
  double T_L() const { return at_position(pb_.L).T; }
  double total_mass() const { return mass_; }
  // x̃1: where the integration stopped before the wall, and why; nullopt if it reached the wall.
  std::optional<double> x1() const;
  StopReason stop_reason() const { return stop_; }
  const SolverWork& work() const { return work_; }

 private:
  struct Impl;
  HydroProblem pb_;
  std::unique_ptr<Impl> impl_;
  double p_ = 0, Phi0_ = 0, mass_ = 0, x_stop_ = 0;
  StopReason stop_ = StopReason::Wall;
  SolverWork work_;
};

}  // namespace knudsen::models
