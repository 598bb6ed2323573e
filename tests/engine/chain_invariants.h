#pragma once
// The invariants every run of the chain keeps, checked by the engine tests.
#include <algorithm>
#include <cmath>

#include "approx.h"
#include "engine/chain.h"

namespace knudsen::test {

// Ordering and bounds of the rods at the chain's current time; returns the smallest contact
// distance x_{i+1} - x_i - d found.
inline double check_ordering(const engine::Chain& chain) {
  const engine::System& s = chain.system();
  double smallest = s.L;
  for (int i = 0; i < s.N; ++i) {
    const double x = chain.centre(i);
    REQUIRE(x >= 0.5 * s.d);
    REQUIRE(x <= s.L - 0.5 * s.d);
    if (i + 1 < s.N) smallest = std::min(smallest, chain.centre(i + 1) - x - s.d);
  }
  for (int k = 0; k <= s.N; ++k) REQUIRE(chain.gap(k) >= 0);
  return smallest;
}

// Energy in by the hot wall minus energy lost in collisions equals the change of kinetic
// energy, to the round-off of the accumulated sums (relative `rel` of the energy turned over).
inline void check_energy_budget(const engine::Chain& chain, double ke_start, double rel = 1e-9) {
  const auto& c = chain.counters();
  const double budget = static_cast<double>(c.energy_injected - c.energy_dissipated);
  const double change = chain.kinetic_energy() - ke_start;
  // The energy turned over: the hot wall both gives and takes, so its net input can be small.
  const double scale = ke_start + chain.kinetic_energy() +
                       std::fabs(static_cast<double>(c.energy_injected)) +
                       static_cast<double>(c.energy_dissipated);
  CAPTURE(budget, change, scale, c.collisions);
  CHECK(std::fabs(budget - change) <= rel * scale);
}

}  // namespace knudsen::test
