#pragma once
// The parameters of the commands a scene file drives (md, hydro, hybrid), each declared once.
// A command accepts, in a scene file, the scene keys the others declare, with their kinds and
// choices (scene_specs), so that one scene drives all three and a wrong value of any key is
// refused by every command that reads the scene. Header-only, so that the tests and the fuzzer
// see the same lists as the binary.
#include <string>
#include <vector>

#include "common/error.h"
#include "common/params.h"
#include "common/scene_keys.h"
#include "engine/system.h"
#include "runs/observables.h"

namespace knudsen::commands {

inline std::vector<ParamSpec> system_specs() {
  using K = ParamKind;
  return {
      {"N", K::Integer, 187, "number of rods"},
      {"L", K::Real, 1000.0, "tube length"},
      {"d", K::Real, 1.0,
       "rod diameter, the length unit of the paper's x and 1/n (md: 0 for points)"},
      {"e", K::Real, 0.9999, "coefficient of restitution, 0 < e <= 1"},
      {"T0", K::Real, 1.0, "temperature of the hot wall, the unit of T"},
  };
}

// The system of the parameters, validated by engine::System (the same messages everywhere).
inline engine::System system_of(const Params& p) {
  return engine::System::checked(p.integer("N"), p.real("L"), p.real("d"), p.real("e"),
                                 p.real("T0"));
}

inline std::vector<ParamSpec> md_specs() {
  using K = ParamKind;
  auto specs = system_specs();
  const std::vector<ParamSpec> own = {
      {"init", K::Choice, "cluster", "initial condition", {"cluster", "homogeneous"}},
      {"transient", K::Real, 0.0, "simulated and discarded before averaging, in t0 = L sqrt(m/T0)"},
      {"duration", K::Real, nullptr, "averaging time, in t0"},
      {"seed", K::Integer, 1, "random seed (same seed and binary: same bits)"},
      {"bin",
       K::Real,
       nullptr,
       "bin width of the profiles [default d, or L/1000 when d = 0]",
       {},
       true},
      {"trace-every",
       K::Real,
       nullptr,
       "interval of the x_CM trace, in t0 [default duration/4096]",
       {},
       true},
      {"observe", K::Text, "profile,exchange,trace",
       "what the run measures, comma-separated: profile (n, T, u), exchange (E_exch), trace "
       "(x_CM); what is left out costs nothing and is written as zeros (profile, exchange) or an "
       "empty trace"},
      {"out", K::Text, nullptr, "output JSON file", {}, false, false},
      {"csv", K::Text, nullptr, "also write the profile as CSV", {}, true, false},
      {"partial",
       K::Text,
       nullptr,
       "with --max-duration: write the result so far to this file after every round",
       {},
       true,
       false},
      {"quiet", K::Switch, nullptr, "no progress on stderr", {}, false, false},
      {"duration-scale",
       K::Real,
       1.0,
       "multiplies the duration (the pipeline's fidelity levels)",
       {},
       false,
       false},
      {"replicas", K::Integer, 1,
       "independent replicas, seeds derived from --seed, merged exactly"},
      {"replicas-at-most",
       K::Integer,
       nullptr,
       "run at most this many of the replicas, each averaging longer by replicas over it, so "
       "that the total is kept (the pipeline's quick level)",
       {},
       true,
       false},
      {"first-replica",
       K::Integer,
       0,
       "index of the first replica (for shards merged later)",
       {},
       false,
       false},
      {"threads",
       K::Integer,
       1,
       "threads running the replicas (the result does not depend on it)",
       {},
       false,
       false},
      {"target-error",
       K::Real,
       nullptr,
       "run until the observable's standard error is at most this (duration doubles each round)",
       {},
       true},
      {"observable", K::Choice, "dilute-n", "what --target-error aims at",
       runs::observable_names()},
      {"max-duration",
       K::Real,
       nullptr,
       "averaging in rounds, each twice as long as the last, up to this time in t0 (with "
       "--target-error: the longest averaging time)",
       {},
       true},
      {"max-collisions",
       K::Real,
       nullptr,
       "with --max-duration: end before a round that would take the run's collisions (transient "
       "included) beyond this; the cost bounded without the bits depending on the machine",
       {},
       true},
      {"after-clustering",
       K::Real,
       nullptr,
       "with --max-duration: a replica ends at the first round end by which it has been in the "
       "one-commuter state for good this long (t0), the run when every replica has; the others "
       "run to max-duration (meta.state)",
       {},
       true},
      {"snapshot-every",
       K::Real,
       nullptr,
       "sample snapshots at this interval (t0) instead of exact time averages (the paper's "
       "protocol, for comparison)",
       {},
       true},
      {"snapshot-at",
       K::Text,
       nullptr,
       "write the configuration (every rod's centre and velocity) at these comma-separated times "
       "in t0 from the initial condition, e.g. 0,1000, into the JSON's \"snapshots\"",
       {},
       true},
      {"tc", K::Real, 0.0,
       "TC model (Luding & McNamara): a collision within this time (t0) of either rod's previous "
       "one is elastic; 0: off"},
      {"checkpoint",
       K::Text,
       nullptr,
       "write the run's whole state to this file now and then (atomically)",
       {},
       true,
       false},
      {"checkpoint-every",
       K::Real,
       60.0,
       "with --checkpoint: seconds of wall time between checkpoints (0: every slice)",
       {},
       false,
       false},
      {"resume",
       K::Text,
       nullptr,
       "continue the run from this checkpoint (same binary, same parameters)",
       {},
       true,
       false},
      {"rare-reference",
       K::Text,
       nullptr,
       "a longer md result of the same N, e and L/d whose multi-commuter rate the summaries use",
       {},
       true,
       false},
  };
  specs.insert(specs.end(), own.begin(), own.end());
  return specs;
}

// The keys of both continuum models: the system, the sampling, the outputs.
inline std::vector<ParamSpec> continuum_specs() {
  auto specs = system_specs();
  specs.push_back({"points", ParamKind::Integer, 400,
                   "number of profile samples, denser where it changes fast"});
  specs.push_back({"out", ParamKind::Text, nullptr, "output JSON file", {}, false, false});
  specs.push_back(
      {"csv", ParamKind::Text, nullptr, "also write the profile as CSV", {}, true, false});
  return specs;
}

inline std::vector<ParamSpec> hydro_specs() {
  auto specs = continuum_specs();
  specs.push_back({"C",
                   ParamKind::Real,
                   nullptr,
                   "dissipation constant C = C2/C1 of Eq. (10) (or --fit)",
                   {},
                   true});
  specs.push_back({"fit",
                   ParamKind::Text,
                   nullptr,
                   "fit C to the density profile of this `knudsen md` JSON",
                   {},
                   true});
  specs.push_back({"fit-weights",
                   ParamKind::Choice,
                   "errors",
                   "weights of the --fit: errors (1/n_err^2) or uniform (see src/models/fit_c.h)",
                   {"errors", "uniform"}});
  specs.push_back({"model",
                   ParamKind::Choice,
                   "vdw",
                   "closure: vdw (the paper) or ideal (Du-Li-Kadanoff)",
                   {"vdw", "ideal"}});
  specs.push_back({"method",
                   ParamKind::Choice,
                   "exact",
                   "closed-form solution or the paper's shooting",
                   {"exact", "shooting"}});
  specs.push_back({"rtol", ParamKind::Real, 1e-10, "integrator tolerance of the shooting method"});
  return specs;
}

inline std::vector<ParamSpec> hybrid_specs() {
  auto specs = continuum_specs();
  specs.push_back({"plateau",
                   ParamKind::Choice,
                   "wall",
                   "temperature of the commuting particle: wall (T0, Eq. 16), footnote "
                   "([1-(1-e)/2]^{2(N-1)} T0) or leading ([1-(N-1)(1-e)] T0)",
                   {"wall", "footnote", "leading"}});
  return specs;
}

// Every command a scene drives, with its own parameters.
inline std::vector<CommandSpecs> scene_commands() {
  return {{"md", md_specs()}, {"hydro", hydro_specs()}, {"hybrid", hybrid_specs()}};
}

// A command's own parameters plus the other scene commands' scene keys.
inline std::vector<ParamSpec> scene_specs(const std::string& command) {
  std::vector<ParamSpec> own;
  std::vector<CommandSpecs> others;
  for (const auto& c : scene_commands()) {
    if (c.command == command)
      own = c.specs;
    else
      others.push_back(c);
  }
  return with_foreign_scene_keys(own, others);
}

// The checks both continuum models make: a valid system with rods of finite size (the models'
// lengths are in units of d) and the number of samples.
inline engine::System check_continuum_scene(const Params& p) {
  const engine::System s = system_of(p);
  require(s.d > 0, "d", "> 0 for the continuum models (their lengths are in units of d)",
          to_text(s.d));
  require(p.integer("points") >= 2 && p.integer("points") <= 1000000, "points",
          "an integer in [2, 1000000]", std::to_string(p.integer("points")));
  return s;
}

}  // namespace knudsen::commands
