#pragma once
// What one replica of a run contributes (runs/ensemble.h merges them): its plain bin sums, its
// own blocking errors, its batch series and what its observers recorded. The result's JSON
// (runs/result_json.h) writes and reads it; the summaries (runs/summaries.h) are made from it.
#include <cstdint>
#include <vector>

#include "observers/cluster_state.h"
#include "observers/exact_profile.h"
#include "observers/expansion_digest.h"
#include "observers/expansions.h"
#include "observers/gas_count.h"
#include "runs/replica.h"

namespace knudsen::runs {

// One value per batch of a replica: the window's summed bin sums, S, the E_exch peak and the
// rods' mean centre.
struct ObservableSeries {
  std::vector<double> window_time, window_vel, window_vel2, spread, exch_peak, x_cm;
};

struct ReplicaRecord {
  int index = 0;
  std::uint64_t seed = 0;
  double averaged_time = 0, simulated_time = 0, cpu_seconds = 0;
  double cpu_seconds_transient = 0;  // part of cpu_seconds (both kept through checkpoints)
  // Chain::fingerprint() at the transient's end and at the run's end; 0 in results of builds
  // before fingerprints.
  std::uint64_t fingerprint_transient = 0, fingerprint_end = 0;
  std::uint64_t collisions = 0, hot_wall_hits = 0, collisions_total = 0;
  std::uint64_t elastic_by_tc = 0;  // collisions the TC model made elastic while averaging
  double energy_injected = 0, energy_dissipated = 0, kinetic_energy = 0;
  int batches = 0;
  double batch_length = 0;
  std::vector<observers::BinSums> totals;
  std::vector<double> n_err, u_err, T_err, E_err;
  int bins_visited = 0, n_converged = 0, T_converged = 0, E_converged = 0;
  std::vector<double> trace_t, trace_x_cm;    // total time units; kept for replica 0 only
  std::vector<Configuration> configurations;  // --snapshot-at, total time units
  ObservableSeries series;                    // per batch (observable_series, runs/summaries.h)
  // The cluster's expansions (observers/expansions.h): histograms and the bounded digest.
  std::vector<double> depth_time, launches, arrivals, arrival_sum, arrival_max;
  observers::ExpansionDigest expansions;
  // The rods in the gas (observers/gas_count.h), times in t0; empty in results of builds before.
  observers::GasRecord gas;
  // The state of the rods (observers/cluster_state.h), times in t0; absent (state_recorded
  // false) in results of builds before.
  bool state_recorded = false;
  observers::StateRecord state;
};

}  // namespace knudsen::runs
