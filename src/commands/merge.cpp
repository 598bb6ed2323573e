// knudsen merge: combines shards of one md run (same parameters, disjoint replicas) into the
// result one run of all their replicas gives.
#include <algorithm>
#include <fstream>
#include <set>

#include "common/command.h"
#include "common/error.h"
#include "common/json_file.h"
#include "common/output.h"
#include "engine/system.h"
#include "runs/md_output.h"

namespace knudsen {
namespace {

// Parameters that may differ between shards of one run.
const std::set<std::string> kShardKeys = {"first-replica", "replicas", "threads", "out",
                                          "csv",           "quiet",    "scene"};

nlohmann::json physics_params(const nlohmann::json& params) {
  nlohmann::json p = params;
  for (const auto& k : kShardKeys) p.erase(k);
  return p;
}

int run_merge(int argc, char** argv) {
  std::vector<std::string> inputs;
  std::string out, csv;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h")
      throw HelpRequested{
          "usage: knudsen merge SHARD.json [SHARD.json ...] --out F.json [--csv F.csv]\n"
          "  Merges md results of one run with disjoint replicas (e.g. --first-replica).\n"};
    if (a == "--out" || a == "--csv") {
      if (i + 1 >= argc) throw UsageError("flag " + a + " needs a file name");
      (a == "--out" ? out : csv) = argv[++i];
    } else if (a.rfind("--", 0) == 0) {
      throw UsageError("unknown flag " + a + " for knudsen merge (known: out, csv)");
    } else {
      inputs.push_back(a);
    }
  }
  if (inputs.empty()) throw UsageError("knudsen merge needs at least one md result file");
  if (out.empty()) throw UsageError("parameter out is required: give --out FILE.json");

  std::vector<runs::ReplicaRecord> records;
  nlohmann::json first;
  for (const auto& path : inputs) {
    const nlohmann::json j = read_json_file(path, "input");
    if (!j.contains("meta") || !j["meta"].contains("params") || !j.contains("replicas"))
      throw UsageError("input " + path +
                       " is not a knudsen md result (no meta.params or replicas)");
    if (first.is_null()) {
      first = j;
    } else if (physics_params(j["meta"]["params"]) != physics_params(first["meta"]["params"])) {
      throw UsageError("input " + path + " was run with other parameters than " + inputs.front() +
                       " (only first-replica, replicas, threads and file names may differ)");
    } else if (j["meta"]["version"] != first["meta"]["version"]) {
      throw UsageError("input " + path + " comes from version " + j["meta"]["version"].dump() +
                       ", not " + first["meta"]["version"].dump());
    }
    for (const auto& r : j["replicas"]) records.push_back(runs::record_from_json(r, path));
  }
  std::sort(records.begin(), records.end(),
            [](const auto& a, const auto& b) { return a.index < b.index; });
  for (std::size_t i = 1; i < records.size(); ++i)
    if (records[i].index == records[i - 1].index)
      throw UsageError("replica " + std::to_string(records[i].index) +
                       " appears in more than one input");
  check_writable(out, "--out");
  if (!csv.empty()) check_writable(csv, "--csv");

  const auto& params = first["meta"]["params"];
  const engine::System sys = runs::system_from_params(params, inputs.front());
  nlohmann::json j;
  j["meta"] = first["meta"];
  for (const char* k : {"wall_seconds", "collisions_per_second", "argv", "stop"})
    j["meta"].erase(k);
  j["meta"]["command"] = "merge";
  j["meta"]["merged_from"] = inputs;
  std::vector<std::string> args(argv, argv + argc);
  j["meta"]["merge_argv"] = args;
  runs::write_results(j, records, sys, params.at("bin").get<double>());
  if (!csv.empty()) write_file_atomically(csv, runs::profile_csv(j));
  write_file_atomically(out, dump_json(j));
  return 0;
}

const CommandRegistration reg{"merge", "merge shards of one md run into one result", &run_merge};

}  // namespace
}  // namespace knudsen
