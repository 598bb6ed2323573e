#pragma once
// The physical system of the paper (Sec. II): N identical rods of diameter d and unit mass in a
// tube [0, L], restitution coefficient e, a hot wall at temperature T0 on the left and an elastic
// wall on the right.
#include <string>

namespace knudsen::engine {

struct System {
  int N = 0;
  double L = 0, d = 0, e = 0, T0 = 0;

  double free_length() const { return L - N * d; }  // the box of the equivalent point gas
  double epsilon() const { return 1.0 - e * e; }    // energy fraction lost per collision
  double t0() const;                                // L sqrt(m / T0), the paper's time unit
  double max_x_cm() const { return L - d * (N - 1) / 2.0; }  // close-packed cluster at the wall
  // The paper's units: lengths in d (needs d > 0).
  double L_over_d() const { return L / d; }
  // x̃1 = L/d - (N - 1): the left edge of a close-packed cluster of N - 1 rods (Eq. (17)).
  double x1_packed() const { return L_over_d() - (N - 1); }

  // The one validation of a system, used by every command that reads one. Throws UsageError
  // naming the first parameter that is out of range.
  void validate() const;
  // A validated system from parameters as given; N as a long long, so that an N beyond the range
  // of int is refused by name rather than wrapped.
  static System checked(long long N, double L, double d, double e, double T0);
};

}  // namespace knudsen::engine
