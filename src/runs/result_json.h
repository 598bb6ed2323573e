#pragma once
// The JSON of a molecular-dynamics result, its writer and its one reader, shared by `knudsen md`
// and `knudsen merge` and read back by everything that reads md results.
//
// The writer: the merged "profile", the x_CM "trace" of replica 0, every replica's record under
// "replicas" (so that shards can be merged again), and the run's statistics for "meta".
//
// The reader returns the run's system and meta block and, in the paper's units, its profiles:
//   x̃ = x/d (bin centres), ñ = n d, T̃ = T/T0, ũ = u/sqrt(T0/m), the trace's x̃_CM = x_CM/d,
//   Ẽ_exch = E_exch d τ/T0 with τ = d sqrt(m/T0) (energy per time and length in T0/(τ d)),
// so that one dimensionless system gives the same numbers whatever d, L and T0 it was run in.
// The fit of C, the checks, the report's numbers and merge all read md results through it.
// Every failure is one UsageError naming the file.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/system.h"
#include "runs/replica_record.h"
#include "runs/summaries.h"

namespace knudsen::runs {

// --- the writer ---------------------------------------------------------------------------
nlohmann::json record_to_json(const ReplicaRecord& record);
// Throws UsageError (naming `source`) when the record is malformed. time_unit: the record's t0,
// with which a full expansion list of an older result is digested.
ReplicaRecord record_from_json(const nlohmann::json& j, const std::string& source,
                               double time_unit);

// Fills j["profile"], j["trace"], j["replicas"] and the statistics in j["meta"].
// With `known`, the summaries also apply the rate of a longer run (runs/summaries.h).
void write_results(nlohmann::json& j, const std::vector<ReplicaRecord>& records,
                   const engine::System& system, double bin, const KnownGasRate* known = nullptr);

// A summary as meta.observables holds it (times in t0).
nlohmann::json summary_json(const Summary& s, double t0);

// The system of a result from its meta.params; UsageError naming `source` when a key is missing.
engine::System system_from_params(const nlohmann::json& params, const std::string& source);

// The profile as CSV (the columns of j["profile"]).
std::string profile_csv(const nlohmann::json& j);

// --- the reader ---------------------------------------------------------------------------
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

// The multi-commuter rate of the md result at `path`, a longer run of the system `sys` (the same
// N, e and L/d; UsageError naming the flag otherwise, or when it recorded no gas count).
KnownGasRate known_gas_rate(const std::string& path, const engine::System& sys);

}  // namespace knudsen::runs
