#include "runs/run_control.h"

namespace knudsen::runs {

const std::vector<std::string>& run_control_params() {
  static const std::vector<std::string> names = {
      "out",    "csv",   "quiet",          "threads", "checkpoint", "checkpoint-every",
      "resume", "scene", "rare-reference", "partial"};
  return names;
}

const std::vector<std::string>& shard_params() {
  static const std::vector<std::string> names = {"first-replica", "replicas"};
  return names;
}

nlohmann::json trajectory_params(const nlohmann::json& params) {
  nlohmann::json p = params;
  for (const auto& k : run_control_params()) p.erase(k);
  return p;
}

nlohmann::json shared_by_shards(const nlohmann::json& params) {
  nlohmann::json p = trajectory_params(params);
  for (const auto& k : shard_params()) p.erase(k);
  return p;
}

}  // namespace knudsen::runs
