// libFuzzer target for resuming from a checkpoint (runs/checkpoint.*): the state readers of the
// ensemble, the replicas, the chain, the event tree and the observers. A file damaged by chance
// never reaches them, since its checksum is refused first; so this target damages the payload of
// a real checkpoint and writes it back with a valid header and checksum, as a bug in the writer
// would. An input is a truncation (2 bytes) then byte edits (3 bytes of offset, 1 of value). The
// only acceptable outcomes are a restored run or a UsageError.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "common/checkpoint_file.h"
#include "common/error.h"
#include "runs/checkpoint.h"
#include "runs/replica.h"

namespace {

using namespace knudsen;

const std::string& scratch() {
  static const std::string path = "knudsen-fuzz-" + std::to_string(::getpid()) + ".ckpt";
  return path;
}

runs::MdConfig config() {
  runs::MdConfig c;
  c.system = {4, 8.0, 1.0, 0.9, 1.0};
  c.duration = 8.0;
  c.seed = 7;
  c.bin = 2.0;
  c.trace_every = 1.0;
  c.tc = 1e-6;                 // so that the TC state is stored too
  c.snapshot_at = {0.0, 4.0};  // and configurations, one taken before the checkpoint
  return c;
}

constexpr int kReplicas = 2;
const std::string kParams = "fuzz";

std::vector<runs::Replica> fresh_replicas() {
  std::vector<runs::Replica> r;
  for (int i = 0; i < kReplicas; ++i) r.emplace_back(config(), i);
  return r;
}

// The payload of a checkpoint of a short real run, made once.
const std::string& valid_payload() {
  static const std::string payload = [] {
    std::vector<runs::Replica> replicas = fresh_replicas();
    runs::Checkpointer writer({scratch(), 0.0, "", kParams}, kReplicas, 0);
    for (int i = 0; i < kReplicas; ++i) {
      replicas[i].run_transient();
      replicas[i].advance_to(config().duration / 2);
      writer.slice(replicas[i], i);
    }
    writer.write_if_due({0, config().duration});
    std::string p = read_checkpoint(scratch(), kParams);
    std::atexit([] { std::remove(scratch().c_str()); });
    // The undamaged payload must restore, or every input would only exercise the refusal.
    std::vector<runs::Replica> check = fresh_replicas();
    runs::Checkpointer reader({"", 60.0, scratch(), kParams}, kReplicas, 0);
    if (reader.restore(check).averaging != config().duration) std::abort();
    return p;
  }();
  return payload;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string payload = valid_payload();
  if (size >= 2) {
    const std::size_t keep = (std::size_t{data[0]} << 8 | data[1]) % (payload.size() + 64);
    if (keep < payload.size()) payload.resize(keep);
  }
  for (std::size_t at = 2; at + 4 <= size && !payload.empty(); at += 4) {
    const std::size_t offset =
        std::size_t{data[at]} << 16 | std::size_t{data[at + 1]} << 8 | data[at + 2];
    payload[offset % payload.size()] = static_cast<char>(data[at + 3]);
  }
  write_checkpoint(scratch(), kParams, payload);
  std::vector<runs::Replica> replicas = fresh_replicas();
  runs::Checkpointer reader({"", 60.0, scratch(), kParams}, kReplicas, 0);
  try {
    (void)reader.restore(replicas);
  } catch (const UsageError&) {
  }
  return 0;
}
