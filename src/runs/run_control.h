#pragma once
// The parameters of `knudsen md` that steer how a run is carried out, not what it computes: the
// files, the progress, the threads, the checkpoints. Both the identity of a run stored in its
// checkpoints and merge's test that shards belong to one run leave them out; merge also lets the
// replicas a shard holds differ.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace knudsen::runs {

// out, csv, quiet, threads, checkpoint, checkpoint-every, resume, scene, rare-reference, partial.
const std::vector<std::string>& run_control_params();
// first-replica, replicas: which replicas a shard of a run holds.
const std::vector<std::string>& shard_params();

// meta.params without the run-control parameters: what the trajectories depend on.
nlohmann::json trajectory_params(const nlohmann::json& params);
// ... and without the shard parameters: what every shard of one run shares.
nlohmann::json shared_by_shards(const nlohmann::json& params);

}  // namespace knudsen::runs
