#pragma once
// One binary collision run by the engine (the paper's Fig. 2): two rods of diameter d approach
// each other in a tube long enough that neither reaches a wall, meet once and separate. The
// worldlines x1(t), x2(t) of their centres are sampled from the chain itself, so the velocities
// after the collision are the engine's rule, Eqs. (1)-(2), not a formula copied beside it.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace knudsen::runs {

struct TwoRodSetup {
  double e = 0, v1 = 0, v2 = 0;  // restitution; velocities before, v1 > v2 (units of sqrt(T0/m))
  double d = 1;                  // diameter
  int samples = 401;             // sample times over [0, 2 t_c], the contact at t_c
};

struct Worldlines {
  std::vector<double> t, x1, x2;  // centres; t in units of d / sqrt(T0/m)
  double t_contact = 0;           // when the engine's rods touch
};

// Throws UsageError naming the parameter when e is not in (0, 1], the rods do not approach
// (v1 <= v2), a velocity is not finite, d <= 0 or samples < 8; std::logic_error when the engine
// makes anything but one collision.
Worldlines two_rod_collision(const TwoRodSetup& setup);

// The velocities read off the worldlines: the slopes between the first two samples and between
// the last two (the flights before and after the contact are straight), and the closest
// approach of the centres, which is d for rods that touch and never overlap.
struct MeasuredCollision {
  double v1 = 0, v2 = 0, v1_after = 0, v2_after = 0;
  double closest = 0;
};
MeasuredCollision measure_collision(const Worldlines& w);

// The JSON of `knudsen collision`: {"worldlines": {"t", "x1", "x2"}, "t_contact"}, and its
// reader (UsageError naming `source` when malformed).
nlohmann::json worldlines_to_json(const Worldlines& w);
Worldlines worldlines_from_json(const nlohmann::json& j, const std::string& source);

}  // namespace knudsen::runs
