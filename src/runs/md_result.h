#pragma once
// The one reader of a `knudsen md` result (or of a merge of shards). It returns the run's system
// and meta block and, in the paper's units, its profiles:
//   x̃ = x/d (bin centres), ñ = n d, T̃ = T/T0, ũ = u/sqrt(T0/m), the trace's x̃_CM = x_CM/d,
//   Ẽ_exch = E_exch d τ/T0 with τ = d sqrt(m/T0) (energy per time and length in T0/(τ d)),
// so that one dimensionless system gives the same numbers whatever d, L and T0 it was run in.
// The fit of C, the checks, the report's numbers and merge all read md results through it.
// Every failure is one UsageError naming the file.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/system.h"
#include "runs/ensemble.h"

namespace knudsen::runs {

struct MdResult {
  std::string path;
  engine::System sys;  // from meta.params, validated
  nlohmann::json meta;
  // Profiles (MdContent::Profiles), in the paper's units; null values (T in a bin never
  // visited) are NaN.
  double bin = 0;  // in d
  std::vector<double> x, n, n_err, T, T_err, u, u_err, E, E_err;
  std::vector<double> trace_t, trace_x_cm;  // t in t0, x_CM in d; empty without a trace
  // Every replica's record (MdContent::Records), from which merge rebuilds the profiles.
  std::vector<ReplicaRecord> records;
};

// Profiles: the paper's units need rods of finite size, so d = 0 is refused. Records: the
// replicas' raw sums, for any d.
enum class MdContent { Profiles, Records };

MdResult read_md_result(const std::string& path, MdContent content = MdContent::Profiles);
// The same from a result already parsed (a reader that needs both contents parses it once).
MdResult md_result_from_json(const nlohmann::json& j, const std::string& path, MdContent content);

}  // namespace knudsen::runs
