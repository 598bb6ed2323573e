#include "runs/checkpoint.h"

#include "common/checkpoint_file.h"
#include "common/error.h"
#include "common/state_io.h"

namespace knudsen::runs {

Checkpointer::Checkpointer(const CheckpointConfig& config, int replicas, int first_replica)
    : config_(config),
      first_replica_(first_replica),
      snapshots_(replicas),
      taken_(replicas),
      written_(Clock::now()) {}

EnsembleStage Checkpointer::restore(std::vector<Replica>& replicas) {
  const std::string payload = read_checkpoint(config_.resume, config_.params);
  try {
    StateReader in(payload);
    EnsembleStage stage;
    stage.rounds = static_cast<int>(in.i64());
    stage.averaging = in.f64();
    if (in.u64() != replicas.size() || in.i64() != first_replica_)
      throw CorruptState("it holds other replicas");
    for (std::size_t i = 0; i < replicas.size(); ++i) {
      const std::string bytes = in.text();
      StateReader r(bytes);
      replicas[i].load(r);
      if (!r.at_end()) throw CorruptState("a replica's state is longer than expected");
      snapshots_[i] = bytes;
    }
    if (!in.at_end()) throw CorruptState("trailing bytes");
    return stage;
  } catch (const CorruptState& e) {
    throw UsageError("checkpoint " + config_.resume + ": does not fit this run (" + e.what() + ")");
  }
}

void Checkpointer::slice(const Replica& replica, int slot) {
  if (config_.path.empty()) return;
  // Only this replica's thread writes its slot, so reading it unlocked is safe.
  if (!snapshots_[slot].empty() &&
      Clock::now() - taken_[slot] < std::chrono::duration<double>(config_.every))
    return;
  take(replica, slot);
}

void Checkpointer::refresh(const Replica& replica, int slot) {
  if (!config_.path.empty()) take(replica, slot);
}

void Checkpointer::write_if_due(const EnsembleStage& stage) {
  if (config_.path.empty()) return;
  std::lock_guard<std::mutex> lock(mutex_);
  if (!fresh_ || Clock::now() - written_ < std::chrono::duration<double>(config_.every)) return;
  for (const auto& s : snapshots_)
    if (s.empty()) return;  // a replica that has not finished its first slice yet
  write(stage);
}

void Checkpointer::write_now(const std::vector<Replica>& replicas, const EnsembleStage& stage) {
  if (config_.path.empty()) return;
  for (std::size_t i = 0; i < replicas.size(); ++i) take(replicas[i], static_cast<int>(i));
  std::lock_guard<std::mutex> lock(mutex_);
  write(stage);
}

void Checkpointer::take(const Replica& replica, int slot) {
  StateWriter w;
  replica.save(w);
  std::lock_guard<std::mutex> lock(mutex_);
  snapshots_[slot] = w.bytes();
  taken_[slot] = Clock::now();
  fresh_ = true;
}

void Checkpointer::write(const EnsembleStage& stage) {
  StateWriter w;
  w.i64(stage.rounds);
  w.f64(stage.averaging);
  w.u64(snapshots_.size());
  w.i64(first_replica_);
  for (const auto& s : snapshots_) w.text(s);
  write_checkpoint(config_.path, config_.params, w.bytes());
  written_ = Clock::now();
  fresh_ = false;
}

}  // namespace knudsen::runs
