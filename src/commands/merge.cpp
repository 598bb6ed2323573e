// knudsen merge: combines shards of one md run (same parameters, disjoint replicas) into the
// result one run of all their replicas gives.
#include <algorithm>
#include <optional>

#include "common/command.h"
#include "common/error.h"
#include "common/output.h"
#include "engine/system.h"
#include "runs/gas_statistics.h"
#include "runs/result_json.h"
#include "runs/run_control.h"

namespace knudsen {
namespace {

// The parameters that may differ between shards, for the message.
std::string join_names() {
  std::string s;
  for (const auto* list : {&runs::shard_params(), &runs::run_control_params()})
    for (const auto& k : *list) s += (s.empty() ? "" : ", ") + k;
  return s;
}

int run_merge(int argc, char** argv) {
  std::vector<std::string> inputs;
  std::string out, csv, reference;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h")
      throw HelpRequested{
          "usage: knudsen merge SHARD.json [SHARD.json ...] --out F.json [--csv F.csv]\n"
          "                     [--rare-reference LONGER.json]\n"
          "  Merges md results of one run with disjoint replicas (e.g. --first-replica).\n"};
    if (a == "--out" || a == "--csv" || a == "--rare-reference") {
      if (i + 1 >= argc) throw UsageError("flag " + a + " needs a file name");
      (a == "--out" ? out : a == "--csv" ? csv : reference) = argv[++i];
    } else if (a.rfind("--", 0) == 0) {
      throw UsageError("unknown flag " + a +
                       " for knudsen merge (known: out, csv, rare-reference)");
    } else {
      inputs.push_back(a);
    }
  }
  if (inputs.empty()) throw UsageError("knudsen merge needs at least one md result file");
  if (out.empty()) throw UsageError("parameter out is required: give --out FILE.json");

  std::vector<runs::ReplicaRecord> records;
  nlohmann::json meta;                              // the first input's
  nlohmann::json shards = nlohmann::json::array();  // each md run's own provenance
  engine::System sys;
  for (const auto& path : inputs) {
    const runs::MdResult m = runs::read_md_result(path, runs::MdContent::Records);
    if (meta.is_null()) {
      meta = m.meta;
      sys = m.sys;
    } else if (runs::shared_by_shards(m.meta.at("params")) !=
               runs::shared_by_shards(meta.at("params"))) {
      throw UsageError("input " + path + " was run with other parameters than " + inputs.front() +
                       " (only " + join_names() + " may differ)");
    } else if (m.meta.value("version", nlohmann::json()) !=
               meta.value("version", nlohmann::json())) {
      throw UsageError("input " + path + " comes from version " +
                       m.meta.value("version", nlohmann::json()).dump() + ", not " +
                       meta.value("version", nlohmann::json()).dump());
    }
    records.insert(records.end(), m.records.begin(), m.records.end());
    if (m.meta.contains("shards")) {  // a merge's inputs are the shards of the merge
      for (const auto& sh : m.meta.at("shards")) shards.push_back(sh);
      continue;
    }
    nlohmann::json replicas = nlohmann::json::array();
    for (const auto& r : m.records) replicas.push_back(r.index);
    shards.push_back({{"file", path},
                      {"version", m.meta.value("version", nlohmann::json())},
                      {"argv", m.meta.value("argv", nlohmann::json())},
                      {"replicas", replicas},
                      {"cpu_seconds", m.meta.value("cpu_seconds", nlohmann::json())},
                      {"wall_seconds", m.meta.value("wall_seconds", nlohmann::json())}});
  }
  std::sort(records.begin(), records.end(),
            [](const auto& a, const auto& b) { return a.index < b.index; });
  for (std::size_t i = 1; i < records.size(); ++i)
    if (records[i].index == records[i - 1].index)
      throw UsageError("replica " + std::to_string(records[i].index) +
                       " appears in more than one input");
  check_writable(out, "--out");
  if (!csv.empty()) check_writable(csv, "--csv");

  const auto& params = meta.at("params");
  nlohmann::json j;
  j["meta"] = meta;
  for (const char* k : {"wall_seconds", "collisions_per_second", "argv", "stop"})
    j["meta"].erase(k);
  j["meta"]["command"] = "merge";
  j["meta"]["merged_from"] = inputs;
  j["meta"]["shards"] = shards;
  std::vector<std::string> args(argv, argv + argc);
  j["meta"]["merge_argv"] = args;
  j["meta"]["merge_version"] = version();  // the md runs' own is meta.version
  std::optional<runs::KnownGasRate> known;
  if (!reference.empty()) known = runs::known_gas_rate(reference, sys);
  runs::write_results(j, records, sys, params.at("bin").get<double>(), known ? &*known : nullptr);
  if (!csv.empty()) write_file_atomically(csv, runs::profile_csv(j));
  write_file_atomically(out, dump_json(j));
  return 0;
}

const CommandRegistration reg{"merge", "merge shards of one md run into one result", &run_merge};

}  // namespace
}  // namespace knudsen
