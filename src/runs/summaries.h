#pragma once
// The summaries of an md run's scalar observables (meta.observables), each with two errors:
//   dilute_n     mean density over the dilute window (runs/observables.h: bin centres in
//                2 <= x~ <= 0.1 x~1), in 1/d
//   plateau_T    temperature there (in T0), the time-weighted <v^2> - <v>^2 of the window
//   spread_S     S = integral over [0, x1] of (n - 1/x1) dx, rods beyond the commuter's share
//                left of the packed boundary x1 = L - (N - 1) d
//   exch_peak_x  where E_exch is largest (in d)
//   x_cm         the mean centre of all N rods, the commuter included (in d), from the binned
//                profile (bin centres); the paper's x_CM of rods 2..N is the trace's
//                (observers/recorder.h), kept for one replica only
// error_blocking: the replicas' within-run estimates (blocking of each replica's batch series),
// combined as independent; error_replicas: the scatter of the R replica values (R - 1 degrees
// of freedom); error: the larger.
//
// converged is false when any of these holds (`reasons` lists every one that does):
//   - fewer than two replicas (no second estimate to compare with);
//   - a replica's blocking estimate did not reach its plateau;
//   - the two variances disagree beyond sampling: with blocking taken as the reference, the
//     ratio F = error_replicas^2 / error_blocking^2 is compared with the two-sided 99% interval
//     of Fisher's F(R - 1, nu), nu the effective (Welch-Satterthwaite) degrees of freedom of the
//     combined blocking variance, each replica contributing its blocks - 1;
//   - one replica carries the scatter (a rare state met by one replica only): the replica
//     furthest from the others, G = |x_i - mean_-i| / (s_-i sqrt(1 + 1/(R - 1))) with the mean
//     and sample deviation of the other R - 1, exceeds the two-sided kConcentrationP quantile of
//     Student's t(R - 2), shared among the R replicas (Grubbs' test with Bonferroni's bound; from
//     4 replicas on);
//   - the run is shorter than the averaging time its expansion statistics ask for the error it
//     reports (DeepExpansions below);
//   - the estimate drifts: the summaries of the first tenth and of the second half of every
//     replica's batches (Geweke's comparison) differ by more than kDriftLimit times the root of
//     the sum of their squared errors: a run not yet stationary, whose replicas may all drift
//     alike and so agree with blocking (tested with 10 kMinBlocks batches or more; the drift
//     itself is computed and written whenever the first tenth holds two batches, whatever else
//     failed, since a drift can hide behind another reason).
#include <limits>
#include <string>
#include <vector>

#include "engine/system.h"
#include "observers/exact_profile.h"
#include "observers/expansion_digest.h"
#include "runs/replica_record.h"

namespace knudsen::runs {

// The bins whose centres lie in the dilute window (runs/observables.h), as [first, last); the
// bin next to the hot wall when the window holds none.
struct WindowBins {
  int first = 0, last = 1;
};
WindowBins window_bins(const engine::System& s, double bin_width, int bins);

ObservableSeries observable_series(const observers::ExactProfile& p, const engine::System& s);

// A quantity's estimate from one replica.
struct ReplicaValue {
  double value = 0, error = 0;  // error: blocking
  double weight = 0;            // averaging time (n, S, peak) or occupation (T)
  int blocks = 0;
  bool plateau = false;
  int index = -1;  // the replica's index in its run (for the reasons)
};

struct Summary {
  double value = 0, error = 0, error_blocking = 0, error_replicas = 0;
  bool converged = false;
  std::vector<std::string> reasons;  // every reason it is not converged (empty when converged)
  std::string reason() const;        // the reasons joined by "; "
  void refuse(std::string why) {     // one more reason: not converged
    converged = false;
    reasons.push_back(std::move(why));
  }
  int replicas = 0;
  double F = 0, F_lo = 0, F_hi = 0;  // the variance ratio and its accepted interval
  // The concentration test: G of the furthest replica, the limit, and that replica's index
  // (NaN, -1: fewer than 4 replicas).
  double G = std::numeric_limits<double>::quiet_NaN(), G_limit = G;
  int furthest = -1;
  // |second half - first tenth| / their combined error (NaN: fewer than 20 batches)
  double drift = std::numeric_limits<double>::quiet_NaN();
  // The averaging time (summed over replicas, time units) the run's expansion statistics ask
  // for the error it reports, and for a 1% error (see Intrusions).
  double needed_time = 0, time_for_1pct = 0, averaged_time = 0;
};

// Combines the replicas' values; the concentration test and the expansion requirement are
// applied by the caller.
Summary summarise(const std::vector<ReplicaValue>& replicas);
// The concentration test (above) on the summary of these values.
constexpr double kConcentrationP = 0.01;
void require_no_concentration(Summary& s, const std::vector<ReplicaValue>& replicas);

// Rare events: the slow states behind the error bars, counted as independent events.
// Deep expansions: the cluster's edge more than kDeepDepth = 0.5 of the free length left of its
// packed place (observers/expansions.h). In their course the edge can reach the dilute window
// (D >= 0.9), and then more than the commuter is there, and the window's density and
// temperature and S move by many times their ordinary error. Deep expansions of one replica that
// start within GasCount::kMerge of the previous one's end are one episode: a second rod in the
// gas makes the edge's depth jump at every pass, hundreds of thousands of times in one stay, and
// those are one event, not many. A run whose expansions reach kReachDepth = 0.25 (half way to
// deep) has a depth distribution whose tail makes them possible; it can then claim an error only
// after kDeep deep episodes (so their frequency is known to about 1/sqrt(kDeep) = 30%).
// Multi-commuter episodes (observers/gas_count.h, already one per independent event): once a
// run has seen one, it can claim an error only after kDeep of them.
//   needed_time   the larger of kDeep T / max(deep episodes, 1) (when the deepest expansion
//                 reached kReachDepth) and kDeep T / effective gas episodes (when there is one
//                 and they are rare, kRareCoverage below), else 0 (T
//                 the averaging time summed over replicas);
//   time_for_1pct the larger of needed_time and T (error / (1% of the value))^2, the time for a
//                 1% error if it falls as 1/sqrt(t).
constexpr int kDeep = 10;
// The rate of multi-commuter episodes known from a longer run of the same system (md
// --rare-reference): a run that saw fewer than kDeep of its own, and averaged less than kDeep
// episodes take at that rate, is too short to have met these states as often as its mean needs.
struct KnownGasRate {
  std::string source;   // the reference run's file
  double episodes = 0;  // its independent episodes, over all its replicas
  double time_t0 = 0;   // its averaging time summed over replicas, t0
  double coverage = 0;  // its episode_coverage
  double needed_t0() const { return episodes > 0 ? kDeep * time_t0 / episodes : 0; }
};
// Episodes count as rare, independent events only while they cover less than kRareCoverage of
// the averaging time. Where more rods than the commuter are the gas's normal state (N = 20,
// e = 0.99: k >= 2 a tenth of the time, in stays shorter than GasCount::kMerge apart, so that
// each replica is one endless episode), their number says nothing, and the blocking error over
// batches much longer than the stays carries them.
constexpr double kRareCoverage = 0.5;
// The fraction of the averaging time (of each replica's first `batches` batches) inside its
// listed multi-commuter episodes, an open one to the end; t0 as in deep_expansions.
double episode_coverage(const std::vector<ReplicaRecord>& records, double t0, int batches);
// Episodes weighted by their durations: an excess that long episodes carry is known only as well
// as the number of episodes that carry it. With durations d_i (listed episodes beginning within
// the first `batches` batches, an open one to the end; episodes beyond a replica's listed ones,
// counted only, are left out, which errs low), n_eff = (sum d_i)^2 / sum d_i^2: n for
// equal durations, about 1 when one episode holds most of the time. The relative error of the
// time at k >= 2 from a Poisson sequence of episodes is 1/sqrt(n_eff), so the rule of ten asks
// for kDeep of these, not of the raw count.
double effective_episodes(const std::vector<ReplicaRecord>& records, double t0, int batches);
struct DeepExpansions {
  int deep = 0;              // expansions deeper than kDeepDepth
  int deep_episodes = 0;     // of these, the independent episodes
  int gas_episodes = 0;      // multi-commuter episodes (listed and dropped)
  double gas_effective = 0;  // effective_episodes
  int into_window = 0;       // of the deep ones, those that reached the dilute window (D >= 0.9)
  double gas_coverage = 0;   // episode_coverage
  double deepest = 0;        // the largest depth of any expansion
  double time_fraction = 0;  // of the averaging time with D >= kDeepDepth
  double averaged_time = 0;  // summed over replicas, time units
  double needed_time = 0, needed_for_deep = 0, needed_for_gas = 0;
};
// `batches`: only the expansions that began within each replica's first `batches` batches, and
// only that much averaging time (kAllBatches: the whole run). Their depths are the full ones, and
// time_fraction is always that of the whole run.
constexpr int kAllBatches = -1;
// t0: the time unit of the records (GasCount::kMerge and the gas episodes are in t0).
DeepExpansions deep_expansions(const std::vector<ReplicaRecord>& records, double t0,
                               int batches = kAllBatches);
// Applies the requirement to a summary (needed_time, time_for_1pct, converged); with `known`,
// also the one of the reference's rate (t0: the time unit of `deep`).
void require_deep_expansions(Summary& s, const DeepExpansions& deep,
                             const KnownGasRate* known = nullptr, double t0 = 1);
// Each replica's value of the observable `name` (one of summary_names()) from its record. With
// `batches` (not kAllBatches) from its batches [first, batches) alone, value and
// blocking error both: a prefix of the run, as if it had stopped there (for exch_peak_x the mean
// of its batches' peaks, which is not the peak of their sum: fit for the drift test only).
std::vector<ReplicaValue> replica_values(const std::vector<ReplicaRecord>& records,
                                         const engine::System& s, double bin,
                                         const std::string& name, int batches = kAllBatches,
                                         int first = 0);
// The same from the batches each replica's mask marks (one mask a replica, in order; a batch
// beyond its mask is left out): the value and its blocking error over those batches alone, as
// for a prefix. Empty masks: the whole run.
using BatchMasks = std::vector<std::vector<char>>;
std::vector<ReplicaValue> replica_values(const std::vector<ReplicaRecord>& records,
                                         const engine::System& s, double bin,
                                         const std::string& name, const BatchMasks& keep);
// The summary of `name` in meta.observables, with its expansion requirement (all but
// exch_peak_x) and its stationarity test (kDriftLimit); with `batches`, that of the prefix
// (replica_values, deep_expansions).
constexpr double kDriftLimit = 3;
Summary observable_summary(const std::vector<ReplicaRecord>& records, const engine::System& s,
                           double bin, const std::string& name, int batches = kAllBatches,
                           const KnownGasRate* known = nullptr);

// The summaries' keys in meta.observables, in order.
const std::vector<std::string>& summary_names();

}  // namespace knudsen::runs
