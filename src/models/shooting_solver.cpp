#include "models/shooting_solver.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <ctime>
#include <functional>
#include <limits>
#include <stdexcept>

#include "models/gsl_brent.h"

namespace knudsen::models {

// The numerics at the singular point. In T̃ the system (13)–(14) has dT̃/dx̃ ∝ T̃^½, which is not
// Lipschitz at T̃ = 0 (where ñ → 1), so an integrator cannot step onto or across it reliably.
// We integrate θ = T̃^½ instead. For the vdw closure, with 1 - ñ = T̃/(p̃ + T̃),
//   dθ/dx̃ = -Φ̃ / (2(p̃ + θ²)),   dΦ̃/dx̃ = -Cε p̃² θ/(p̃ + θ²),   dm/dx̃ = p̃/(p̃ + θ²),
// which is analytic at θ = 0: a trajectory with too large a Φ̃(0) crosses θ = 0 transversally at
// a finite x̃, and the crossing is located to round-off by root finding on the step length. The
// ideal closure stays singular (dθ/dx̃ = -Φ̃/2θ², ñ = p̃/θ²); there the right-hand side refuses
// θ <= 0, GSL shrinks the step towards the singular point, and the point where no step can be
// made is taken as the crossing. Either way the trajectory ends at x̃1 and, as in the paper, the
// flux is frozen at Φ̃ = 0 beyond it (T̃ and ñ keep the values they have at x̃1: 0 and 1 for vdw).
// A trajectory with too small a Φ̃(0) reaches Φ̃ = 0 with T̃ > 0 before the wall; it ends there
// too (continuing would send heat from the cold side, Φ̃ < 0) and is frozen at its T̃.
struct ShootingSolution::Impl {
  struct Node {
    double x;
    std::array<double, 3> y;  // θ, Φ̃, m
  };
  struct Outcome {
    StopReason reason = StopReason::Wall;
    double x = 0;
    std::array<double, 3> y{};
  };

  HydroProblem pb;
  double rtol;
  double p = 1, Ceps = 0;
  SolverWork work;
  gsl_odeiv2_system sys{};
  gsl_odeiv2_step* step = nullptr;   // used by the adaptive evolution
  gsl_odeiv2_step* probe = nullptr;  // single steps for event location and evaluation
  gsl_odeiv2_control* control = nullptr;
  gsl_odeiv2_evolve* evolve = nullptr;
  std::vector<Node> nodes;  // the accepted steps of the final trajectory

  Impl(const HydroProblem& problem, double tol) : pb(problem), rtol(tol) {
    Ceps = pb.C * pb.epsilon;
    sys = gsl_odeiv2_system{&Impl::rhs, nullptr, 3, this};
    step = gsl_odeiv2_step_alloc(gsl_odeiv2_step_rk8pd, 3);
    probe = gsl_odeiv2_step_alloc(gsl_odeiv2_step_rk8pd, 3);
    evolve = gsl_odeiv2_evolve_alloc(3);
  }
  ~Impl() {
    gsl_odeiv2_evolve_free(evolve);
    if (control) gsl_odeiv2_control_free(control);
    gsl_odeiv2_step_free(probe);
    gsl_odeiv2_step_free(step);
  }

  static int rhs(double, const double y[], double f[], void* params) {
    auto* self = static_cast<Impl*>(params);
    ++self->work.function_evaluations;
    const double th = y[0], phi = y[1], p = self->p;
    if (self->pb.model == Model::Vdw) {
      const double q = p + th * th;
      f[0] = -phi / (2 * q);
      f[1] = -self->Ceps * p * p * th / q;
      f[2] = p / q;
    } else {
      if (!(th > 0)) return GSL_EDOM;
      f[0] = -phi / (2 * th * th);
      f[1] = -self->Ceps * p * p / th;
      f[2] = p / (th * th);
    }
    return GSL_SUCCESS;
  }

  // One step of length h from (x, y), no error control; false if the right-hand side refused.
  bool single_step(double x, const std::array<double, 3>& y, double h, std::array<double, 3>& out) {
    out = y;
    if (h == 0) return true;
    std::array<double, 3> err{};
    gsl_odeiv2_step_reset(probe);
    return gsl_odeiv2_step_apply(probe, x, h, out.data(), err.data(), nullptr, nullptr, &sys) ==
           GSL_SUCCESS;
  }

  // The first point in (x0, x0 + h] where min(θ, Φ̃) reaches 0, by Brent on the step length.
  Outcome locate(double x0, const std::array<double, 3>& y0, double h) {
    auto g_of = [&](double t, std::array<double, 3>& y) {
      if (!single_step(x0, y0, t, y)) return -1.0;
      return std::min(y[0], y[1]);
    };
    auto g = [&](double t) {
      std::array<double, 3> y;
      return g_of(t, y);
    };
    const double lo =
        brent_root(g, 0.0, h, 0.0, 4 * std::numeric_limits<double>::epsilon(), 100).lo;
    // Report the last point on the physical side, so θ >= 0 and the state is a computed one.
    Outcome out;
    out.x = x0 + lo;
    g_of(lo, out.y);
    out.reason = out.y[0] <= out.y[1] ? StopReason::TemperatureZero : StopReason::FluxZero;
    return out;
  }

  // Integrates from x̃ = 0 with Φ̃(0) = phi0 until the wall or the first event.
  Outcome integrate(double phi0, bool record) {
    double x = 0, h = std::min(1.0, pb.L) * 1e-3;
    std::array<double, 3> y{1.0, phi0, 0.0};
    set_control(phi0);
    if (record) nodes.assign(1, Node{x, y});
    gsl_odeiv2_evolve_reset(evolve);
    gsl_odeiv2_step_reset(step);
    while (x < pb.L) {
      const double x_prev = x;
      const std::array<double, 3> y_prev = y;
      const int status =
          gsl_odeiv2_evolve_apply(evolve, control, step, &sys, &x, pb.L, &h, y.data());
      if (status != GSL_SUCCESS) {
        // Only the singular ideal closure gets here: no step can approach θ = 0 any further.
        x = x_prev;
        y = y_prev;
        if (record) nodes.push_back(Node{x, y});
        return Outcome{StopReason::TemperatureZero, x, y};
      }
      ++work.steps;
      if (std::min(y[0], y[1]) <= 0) {
        Outcome out = locate(x_prev, y_prev, x - x_prev);
        if (record) nodes.push_back(Node{out.x, out.y});
        return out;
      }
      if (record) nodes.push_back(Node{x, y});
    }
    return Outcome{StopReason::Wall, pb.L, y};
  }

  // ñ beyond the stopping point, where Φ̃ = 0 and T̃ keeps its value.
  double frozen_density(const Outcome& o) const {
    const double T = std::max(o.y[0], 0.0) * std::max(o.y[0], 0.0);
    if (pb.model == Model::Ideal && T == 0) return std::numeric_limits<double>::max();
    return density(pb.model, p, T);
  }

  // Error control relative to each component's own scale: θ <= 1, |Φ̃| <= Φ̃(0), m <= N.
  void set_control(double phi_scale) {
    if (control) gsl_odeiv2_control_free(control);
    const double scale[3] = {1.0, phi_scale > 0 ? phi_scale : 1.0, std::max<double>(1.0, pb.N)};
    control = gsl_odeiv2_control_scaled_new(rtol, rtol, 1.0, 0.0, scale, 3);
  }

  // ∫ñ dx̃ over the tube for the trajectory `o`, with the frozen part beyond its end.
  double mass(const Outcome& o) const {
    return o.y[2] + (o.reason == StopReason::Wall ? 0.0 : frozen_density(o) * (pb.L - o.x));
  }

  // Inner problem: Φ̃(0) such that the tube holds N particles, for the current p̃. The mass
  // grows monotonically with Φ̃(0) (a larger flux cools the gas, and a colder gas is denser), so
  // the root is unique; `guess` seeds the upper bracket. Returns nullopt if even Φ̃(0) = 0 (a
  // uniform gas at T̃ = 1) holds more than N: then p̃ is too high.
  std::optional<double> shoot(double guess) {
    const double N = static_cast<double>(pb.N);
    auto excess = [&](double phi0) { return mass(integrate(phi0, false)) - N; };
    if (excess(0.0) >= 0) return std::nullopt;
    double hi = guess > 0 ? 2 * guess : 1.0;
    for (int k = 0; k < 200 && excess(hi) <= 0; ++k) hi *= 4;
    const BrentRoot r =
        brent_root(excess, 0.0, hi, 0.0, 4 * std::numeric_limits<double>::epsilon(), 200);
    work.inner_iterations += r.iterations;
    return r.root;
  }

  // Outer residual: where the zero-flux point of the trajectory lies relative to the wall, made
  // dimensionless and continuous through the root: (x̃ - L̃)/L̃ < 0 if Φ̃ vanishes early,
  // Φ̃(L̃)/Φ̃(0) >= 0 if flux is left at the wall, above 1 if T̃ reaches 0 first.
  double wall_flux_residual(const Outcome& o, double phi0) const {
    switch (o.reason) {
      case StopReason::FluxZero:
        return (o.x - pb.L) / pb.L;
      case StopReason::Wall:
        return o.y[1] / phi0;
      case StopReason::TemperatureZero:
        return 1 + (pb.L - o.x) / pb.L;
    }
    return 0;
  }
};

// Why the nesting differs from the paper's. The paper fixes ñ(0), shoots Φ̃(0) for Φ̃(L̃) = 0,
// and then adjusts ñ(0) for ∫ñ = N. For dilute systems (p̃ below about 0.07) that inner problem
// has up to three roots Φ̃(0) at one p̃ (the position where Φ̃ vanishes is not monotone in Φ̃(0)),
// the particle count jumps between them, and root finding on ñ(0) can converge onto a jump: for
// N = 187, L̃ = 1000, e = 0.9999, C = 10 it returned a profile holding 40 particles. With the two
// conditions swapped, both roots are unique: for fixed ñ(0) the particle count is monotone in
// Φ̃(0), and along that one-parameter family the zero-flux point moves monotonically with ñ(0).
ShootingSolution::ShootingSolution(const HydroProblem& problem, const ShootingOptions& options)
    : pb_(problem), impl_(std::make_unique<Impl>(problem, options.rtol)) {
  const std::clock_t start = std::clock();
  gsl_error_handler_t* old_handler = gsl_set_error_handler_off();
  Impl& I = *impl_;
  const double N = static_cast<double>(pb_.N);
  double phi_guess = 0;

  // Shoots at p̃ = e^q and leaves that trajectory recorded; returns the outer residual.
  auto residual = [&](double q) {
    I.p = std::exp(q);
    const std::optional<double> phi0 = I.shoot(phi_guess);
    Phi0_ = phi0.value_or(0.0);
    if (phi0) phi_guess = *phi0;
    const Impl::Outcome o = I.integrate(Phi0_, true);
    x_stop_ = o.x;
    stop_ = o.reason;
    mass_ = I.mass(o);
    return phi0 ? I.wall_flux_residual(o, Phi0_) : -1.0;
  };

  // Bracket ln p̃ below the uniform elastic state p̃ = N/(L̃ - bN), which dissipation only lowers.
  double q_hi = std::log(N / (pb_.L - pb_.excluded() * N));
  for (int k = 0; k < 60 && residual(q_hi) > 0; ++k) q_hi += std::log(4.0);
  double q_lo = q_hi - std::log(4.0);
  for (int k = 0; k < 400 && residual(q_lo) < 0; ++k) q_lo -= std::log(4.0);

  // ln p̃ to a few ulps; |q| may be near 0, hence the small absolute part.
  const BrentRoot outer =
      brent_root(residual, q_lo, q_hi, 1e-15, 4 * std::numeric_limits<double>::epsilon(), 200);
  I.work.outer_iterations += outer.iterations;
  const double q = outer.root;
  residual(q);  // leaves the final trajectory recorded at the converged p̃
  p_ = std::exp(q);
  gsl_set_error_handler(old_handler);
  work_ = I.work;
  work_.cpu_seconds = static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
}

ShootingSolution::~ShootingSolution() = default;
ShootingSolution::ShootingSolution(ShootingSolution&&) noexcept = default;

std::optional<double> ShootingSolution::x1() const {
  if (stop_ == StopReason::Wall) return std::nullopt;
  return x_stop_;
}

ProfilePoint ShootingSolution::at_position(double x) const {
  Impl& I = *impl_;
  x = std::clamp(x, 0.0, pb_.L);
  std::array<double, 3> y;
  if (stop_ != StopReason::Wall && x >= x_stop_) {
    y = I.nodes.back().y;
    y[0] = std::max(y[0], 0.0);
    y[2] += I.frozen_density(Impl::Outcome{stop_, x_stop_, y}) * (x - x_stop_);
    y[1] = 0;
  } else {
    auto it = std::upper_bound(I.nodes.begin(), I.nodes.end(), x,
                               [](double v, const Impl::Node& n) { return v < n.x; });
    const Impl::Node& from = *std::prev(it == I.nodes.begin() ? std::next(it) : it);
    if (!I.single_step(from.x, from.y, x - from.x, y)) y = from.y;
  }
  ProfilePoint pt;
  pt.x = x;
  pt.m = y[2];
  pt.T = y[0] * y[0];
  pt.lnT = 2 * std::log(y[0]);
  pt.n = density(pb_.model, p_, pt.T);
  pt.Phi = y[1];
  pt.kappa = conductivity(pb_.model, p_, pt.T);
  pt.ln_kappa = std::log(pt.kappa);
  return pt;
}

}  // namespace knudsen::models
