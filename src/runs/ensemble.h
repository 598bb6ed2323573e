#pragma once
// Independent replicas of one run, on several threads, merged exactly.
//
// What a replica contributes is kept as a ReplicaRecord: its plain bin sums (time integrals of
// 1, v, v^2 and the exchanged energy) and its own blocking error of each profile. Merging adds
// the sums in replica order, so the means of R replicas are the same bits whether they ran in
// one process on any number of threads or as shards merged afterwards. The blocking errors of the
// merged means combine the replicas' errors as independent estimates: for n and E_exch, which are
// time-weighted means of the replicas', var = sum_i (w_i)^2 var_i with w_i = T_i / T; for u and
// T, ratios of sums, the weights are the replicas' shares of the time-integrated occupation of
// the bin. The replica errors use the same weights on the scatter of the replicas' values:
// var = sum_i w_i^2 * sum_i w_i (X_i - X)^2 / (1 - sum_i w_i^2), which is s^2 / R for equal
// weights.
#include <functional>
#include <string>
#include <vector>

#include "runs/checkpoint.h"
#include "runs/replica.h"
#include "runs/replica_record.h"
#include "runs/summaries.h"

namespace knudsen::runs {

ReplicaRecord make_record(const Replica& replica);

// The merged profile. Every quantity X has X_err_blocking (the replicas' blocking errors
// combined), X_err_replicas (the scatter of the replicas' own profiles, R - 1 degrees of
// freedom; NaN with fewer than two replicas in the bin) and X_err, the larger of the two.
struct Combined {
  struct Column {
    std::vector<double> value, err, err_blocking, err_replicas;
  };
  std::vector<double> x;
  Column n, u, T, E;
  double averaged_time = 0;
  int bins_visited = 0, n_converged = 0, T_converged = 0, E_converged = 0;
};

// Bin geometry: the centres and widths of the bins (as ExactProfile makes them).
Combined combine(const std::vector<ReplicaRecord>& records, const std::vector<double>& x,
                 const std::vector<double>& width);

// The estimate of an observable a run aims its accuracy at (--observable; the list and the
// dilute region are in runs/observables.h).
// dilute-n and plateau-T are the run's summaries of dilute_n and plateau_T (runs/observables.h),
// with the larger of the blocking and replica errors; profile-n the combined profile's.
struct TargetEstimate {
  double value = 0, error = 0;  // the observable and its error as the target compares it
  bool converged = false;       // dilute-n, plateau-T: the summary's rule; profile-n: plateaus
  std::string reason;           // why not converged
};
TargetEstimate target_estimate(const std::vector<Replica>& replicas, const std::string& observable);

struct EnsembleConfig {
  MdConfig md;
  int replicas = 1, first_replica = 0, threads = 1;
  double target_error = 0;  // 0: run for md.duration exactly
  std::string observable = "dilute-n";
  // > 0: the averaging runs in rounds, each twice as long as the last, up to this (time units),
  // stopping early at the target error when one is set or before a round that would take the
  // run's collisions, transient included, beyond max_collisions (0: no cap). A cap in collisions
  // rather than CPU seconds bounds the cost and keeps the bits independent of the machine.
  double max_duration = 0;
  double max_collisions = 0;
  // > 0 (t0, with max_duration): a replica ends its run at the first round end by which it has
  // clustered for good (observers/cluster_state.h) at least this long before, and the run ends
  // once every replica has: the clustering time and this much averaging beyond it are then in
  // hand. The others run on to max_duration, where their clustering times are censored.
  double after_clustering_t0 = 0;
  CheckpointConfig checkpoint;
  // Called after every round that the run continues beyond (e.g. to write the result so far).
  std::function<void(const std::vector<Replica>&, int rounds)> round_done;
};

struct EnsembleResult {
  std::vector<ReplicaRecord> records;
  std::string stop_reason;
  TargetEstimate target;
  int rounds = 0;
  double averaged_time = 0;  // per replica
};

// Progress: (fraction done, collisions so far, seconds) from the calling thread every second.
using EnsembleProgress = std::function<void(double, double, double)>;

// A stop request (runs/interruption.h) ends it early: the checkpoint, when one is configured,
// is written with every replica where it stands, and Interrupted is thrown.
EnsembleResult run_ensemble(const EnsembleConfig& config, const EnsembleProgress& progress = {});

}  // namespace knudsen::runs
