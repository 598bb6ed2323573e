#pragma once
// The scene keys of the continuum commands (hydro, hybrid): the system's, shared with
// `knudsen md`. The MD-only keys are added by with_foreign_scene_keys, so one scene file drives
// the simulation and both models.
#include <string>
#include <vector>

#include "common/error.h"
#include "common/params.h"

namespace knudsen::commands {

inline std::vector<ParamSpec> continuum_scene_specs() {
  return {
      {"N", ParamKind::Integer, 187, "number of particles"},
      {"L", ParamKind::Real, 1000.0, "tube length"},
      {"d", ParamKind::Real, 1.0, "particle diameter (the length unit of x and 1/n)"},
      {"e", ParamKind::Real, 0.9999, "coefficient of restitution"},
      {"T0", ParamKind::Real, 1.0, "temperature of the hot wall (the unit of T)"},
      {"points", ParamKind::Integer, 400,
       "number of profile samples, denser where it changes fast"},
      {"out", ParamKind::Text, nullptr, "output JSON file", {}, false, false},
      {"csv", ParamKind::Text, nullptr, "also write the profile as CSV", {}, true, false},
  };
}

// The checks common to hydro and hybrid; each names the parameter and its allowed values.
inline void check_continuum_scene(const Params& p) {
  require(p.integer("N") >= 1, "N", "an integer >= 1", std::to_string(p.integer("N")));
  require(p.real("L") > 0, "L", "> 0", to_text(p.real("L")));
  require(p.real("d") > 0, "d", "> 0", to_text(p.real("d")));
  require(p.real("e") >= 0 && p.real("e") <= 1, "e", "in [0, 1]", to_text(p.real("e")));
  require(p.real("T0") > 0, "T0", "> 0", to_text(p.real("T0")));
  require(p.integer("points") >= 2 && p.integer("points") <= 1000000, "points",
          "an integer in [2, 1000000]", std::to_string(p.integer("points")));
}

}  // namespace knudsen::commands
