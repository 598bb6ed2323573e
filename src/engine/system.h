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

  // Throws UsageError naming the first parameter that is out of range.
  void validate() const;
};

}  // namespace knudsen::engine
