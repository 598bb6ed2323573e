#pragma once
// Checkpoints of an ensemble run, and resuming from one.
//
// Replicas are independent, so a checkpoint need not catch them all at one moment: each
// replica's thread serialises its own replica at the end of a slice (between two events, where
// the state is complete) when its last snapshot is older than the interval, and the main thread
// writes the latest snapshot of every replica to the file, with the ensemble's stage (completed
// rounds and the current averaging target), atomically. On resume every replica continues from
// its snapshot towards the stage's target: the slices it ran before are no-ops, and slice ends
// do not change the trajectory, so the run ends with the same bits as one never interrupted.
#include <chrono>
#include <mutex>
#include <string>
#include <vector>

#include "runs/replica.h"

namespace knudsen::runs {

struct CheckpointConfig {
  std::string path;    // empty: no checkpoints
  double every = 60;   // seconds of wall time between checkpoint files (0: as often as possible)
  std::string resume;  // a checkpoint to continue from (empty: start afresh)
  std::string params;  // canonical text of the parameters the trajectory depends on
};

// Where the ensemble is: rounds completed, and the averaging time of the current round.
struct EnsembleStage {
  int rounds = 0;
  double averaging = 0;
};

class Checkpointer {
 public:
  Checkpointer(const CheckpointConfig& config, int replicas, int first_replica);

  // Loads the replicas (constructed from the same config) and returns the stored stage; throws
  // UsageError when the file is not a checkpoint of this run.
  EnsembleStage restore(std::vector<Replica>& replicas);
  // From a replica's thread at the end of a slice.
  void slice(const Replica& replica, int slot);
  // From the main thread, between rounds: snapshots the replica now, whatever the interval.
  void refresh(const Replica& replica, int slot);
  // From the main thread: writes the file when the interval has passed and a snapshot is new.
  void write_if_due(const EnsembleStage& stage);
  // A run that stops early: with every replica thread ended, snapshots each replica where it
  // stands and writes the file at once.
  void write_now(const std::vector<Replica>& replicas, const EnsembleStage& stage);

 private:
  using Clock = std::chrono::steady_clock;
  CheckpointConfig config_;
  int first_replica_;
  std::mutex mutex_;
  std::vector<std::string> snapshots_;
  std::vector<Clock::time_point> taken_;
  Clock::time_point written_;
  bool fresh_ = false;

  void take(const Replica& replica, int slot);
  void write(const EnsembleStage& stage);  // with mutex_ held
};

}  // namespace knudsen::runs
