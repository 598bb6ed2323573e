#pragma once
// The outputs of `knudsen md`, `hydro` and `hybrid` as the pipeline reads them back: the system
// parameters, the profile columns (null, e.g. T in an unvisited bin, becomes NaN) and the meta
// block. Reading fails with a UsageError naming the file, so a broken data file stops `make check`
// with a message rather than a crash.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/system.h"

namespace knudsen::pipeline {

struct System : engine::System {
  double L_over_d() const { return L / d; }
  // x̃1 = L/d - (N - 1): the left edge of a close-packed cluster of N - 1 rods (Eq. (17)).
  double x1_packed() const { return L_over_d() - (N - 1); }
};

struct MdData {
  std::string path;
  System sys;
  double bin = 0;                                       // in d
  std::vector<double> x, n, n_err, T, T_err, E, E_err;  // x in d, n in 1/d, T in T0
  std::vector<double> trace_t, trace_x_cm;              // t in t0, x_cm in units of length
  nlohmann::json meta;
};

// A continuum profile (hydro or hybrid): x in d, n in 1/d, T in T0; kappa empty for hybrid.
struct ModelData {
  std::string path;
  System sys;
  std::vector<double> x, n, T, kappa;
  nlohmann::json meta;
};

MdData load_md(const std::string& path);
ModelData load_model(const std::string& path);

// The JSON value at a pointer such as "/meta/C"; UsageError naming the file if it is absent.
nlohmann::json value_at(const nlohmann::json& j, const std::string& pointer,
                        const std::string& path);

}  // namespace knudsen::pipeline
