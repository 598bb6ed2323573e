#pragma once
// The observables of an md run that a run can aim its accuracy at (--target-error), that its
// output summarises and that the checks and the report quote, and the one definition of the
// dilute region they are measured in.
#include <string>
#include <vector>

#include "engine/system.h"
#include "observers/exact_profile.h"

namespace knudsen::runs {

// The dilute region next to the hot wall, where one rod commutes: bin centres in
// [2 d, 0.1 x̃1 d], i.e. 2 <= x̃ <= 0.1 x̃1 in the paper's units (x̃1 = L/d - (N - 1)), away from
// the half-bin at the wall and from the cluster's deepest expansions. With d = 0 it is [0, L/10].
struct Window {
  double lo = 0, hi = 0;
  bool contains(double x) const { return x >= lo && x <= hi; }
};
Window dilute_window(const engine::System& s);       // in units of length, as md bins are
Window dilute_window_in_d(const engine::System& s);  // in units of d (needs d > 0)

// The observables, by name:
//   dilute-n   mean density in the dilute region; its error relative to the value
//   plateau-T  temperature in the dilute region, in units of T0; its error in T0
//   profile-n  the largest n(x); the error is the largest standard error of n(x) relative to it
struct Observable {
  std::string name, help;
};
const std::vector<Observable>& observables();
std::vector<std::string> observable_names();

// The centres and widths of a profile's bins (the last one may be cut short by the wall), which
// the profile's columns and the combined replicas are laid out on.
struct BinGeometry {
  std::vector<double> x, width;
};
BinGeometry bin_geometry(const observers::ExactProfile& p);

}  // namespace knudsen::runs
