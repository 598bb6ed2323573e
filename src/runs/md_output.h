#pragma once
// The JSON of a molecular-dynamics result, shared by `knudsen md` and `knudsen merge`: the merged
// "profile", the x_CM "trace" of replica 0, every replica's record under "replicas" (so that
// shards can be merged again), and the run's statistics for "meta".
#include <nlohmann/json.hpp>
#include <vector>

#include "engine/system.h"
#include "runs/ensemble.h"

namespace knudsen::runs {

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

}  // namespace knudsen::runs
