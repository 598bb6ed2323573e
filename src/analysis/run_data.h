#pragma once
// The outputs of `knudsen hydro` and `hybrid` as the pipeline reads them back: the system
// parameters, the profile columns (null becomes NaN) and the meta block. md results are read by
// runs/result_json.h. Reading fails with a UsageError naming the file, so a broken data file stops
// `make check` with a message rather than a crash.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "common/json_file.h"
#include "engine/system.h"
#include "runs/result_json.h"

namespace knudsen::analysis {

using System = engine::System;
using runs::MdResult;

// A continuum profile (hydro or hybrid): x in d, n in 1/d, T in T0; kappa empty for hybrid.
struct ModelData {
  std::string path;
  System sys;
  std::vector<double> x, n, T, kappa;
  nlohmann::json meta;
};

MdResult load_md(const std::string& path);  // runs::read_md_result with its profiles
ModelData load_model(const std::string& path);

// When the model's C comes from a fit that ran to its bracket's bound (meta.fit.at_bound): what
// to say instead of a number; empty otherwise.
std::string fit_at_bound(const ModelData& m);

}  // namespace knudsen::analysis
