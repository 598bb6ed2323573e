#include "runs/ensemble.h"

#include <Eigen/Dense>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>
#include <thread>

#include "observers/profile_statistics.h"
#include "runs/interruption.h"
#include "runs/observables.h"

namespace knudsen::runs {

ReplicaRecord make_record(const Replica& r) {
  ReplicaRecord rec;
  const auto& p = r.recorder.profile;
  const auto st = observers::profile_statistics(p);
  const auto& c = r.chain.counters();
  rec.index = r.index;
  rec.seed = r.seed;
  rec.averaged_time = p.averaged_time();
  rec.simulated_time = r.chain.time();
  rec.cpu_seconds = r.cpu_seconds;
  rec.cpu_seconds_transient = r.cpu_seconds_transient;
  rec.fingerprint_transient = r.fingerprint_transient;
  rec.fingerprint_end = r.chain.fingerprint();
  rec.collisions = r.collisions();
  rec.hot_wall_hits = r.hot_wall_hits();
  rec.collisions_total = c.collisions;
  rec.elastic_by_tc = c.elastic_by_tc - r.at_start.elastic_by_tc;
  rec.energy_injected = static_cast<double>(c.energy_injected);
  rec.energy_dissipated = static_cast<double>(c.energy_dissipated);
  rec.kinetic_energy = r.chain.kinetic_energy();
  rec.batches = st.batches;
  rec.batch_length = st.batch_length;
  for (int k = 0; k < p.bins(); ++k) rec.totals.push_back(p.total(k));
  rec.n_err = st.n_err;
  rec.u_err = st.u_err;
  rec.T_err = st.T_err;
  rec.E_err = st.E_err;
  rec.bins_visited = st.bins_considered;
  rec.n_converged = st.n_converged;
  rec.T_converged = st.T_converged;
  rec.E_converged = st.E_converged;
  rec.configurations = r.configurations;
  rec.series = observable_series(p, r.chain.system());
  const auto& x = r.recorder.expansions;
  rec.depth_time = x.depth_time;
  rec.launches = x.launches;
  rec.arrivals = x.arrivals;
  rec.arrival_sum = x.arrival_sum;
  rec.arrival_max = x.arrival_max;
  rec.expansions =
      x.digest(p.averaged_time(), st.batch_length, static_cast<int>(rec.series.window_time.size()));
  rec.gas = r.recorder.gas.record(p.averaged_time());
  rec.state_recorded = r.recorder.state.enabled();
  rec.state = r.recorder.state.record(p.averaged_time() / r.chain.system().t0());
  if (r.index == 0) {
    rec.trace_t = r.recorder.trace_t;
    rec.trace_x_cm = r.recorder.trace_x_cm;
  }
  return rec;
}

namespace {

// The weighted replica scatter of each column of `values` (replicas x bins), with `weights` of
// the same shape (each column summing to one over the replicas that count); NaN where fewer
// than two replicas carry weight.
Eigen::ArrayXd replica_error(const Eigen::ArrayXXd& values, const Eigen::ArrayXXd& weights,
                             const Eigen::ArrayXd& centre) {
  const Eigen::ArrayXXd dev = values.rowwise() - centre.transpose();
  const Eigen::ArrayXd ss = (weights * dev * dev).colwise().sum().transpose();
  const Eigen::ArrayXd w2 = weights.square().colwise().sum().transpose();
  Eigen::ArrayXd err(values.cols());
  for (Eigen::Index k = 0; k < values.cols(); ++k)
    err[k] = w2[k] < 1 - 1e-12 ? std::sqrt(w2[k] * ss[k] / (1 - w2[k]))
                               : std::numeric_limits<double>::quiet_NaN();
  return err;
}

void fill(Combined::Column& c, const std::vector<double>& value, const std::vector<double>& blk,
          const Eigen::ArrayXd& rep) {
  c.value = value;
  c.err_blocking = blk;
  c.err_replicas.assign(rep.data(), rep.data() + rep.size());
  c.err.resize(value.size());
  for (std::size_t k = 0; k < value.size(); ++k)
    c.err[k] = std::isfinite(rep[k]) ? std::max(blk[k], rep[k]) : blk[k];
}

}  // namespace

Combined combine(const std::vector<ReplicaRecord>& records, const std::vector<double>& x,
                 const std::vector<double>& width) {
  Combined c;
  c.x = x;
  const std::size_t K = x.size();
  const Eigen::Index R = static_cast<Eigen::Index>(records.size());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const auto& r : records) {
    c.averaged_time += r.averaged_time;
    c.n_converged += r.n_converged;
    c.T_converged += r.T_converged;
    c.E_converged += r.E_converged;
    c.bins_visited += r.bins_visited;
  }
  const double T = c.averaged_time;
  // Per replica and bin: n, E_exch, u, T and the weights of each.
  Eigen::ArrayXXd vn(R, K), vE(R, K), vu(R, K), vT(R, K), wt(R, K), wo(R, K);
  std::vector<double> n, n_blk, E, E_blk, u, u_blk, Tv, T_blk;
  for (std::size_t k = 0; k < K; ++k) {
    observers::BinSums s;
    double bn = 0, bE = 0;
    for (Eigen::Index i = 0; i < R; ++i) {
      const auto& r = records[i];
      const auto& t = r.totals[k];
      s += t;
      const double w = r.averaged_time / T;
      bn += w * w * r.n_err[k] * r.n_err[k];
      bE += w * w * r.E_err[k] * r.E_err[k];
      wt(i, k) = w;
      vn(i, k) = t.time / (r.averaged_time * width[k]);
      vE(i, k) = t.exchange / (r.averaged_time * width[k]);
    }
    n.push_back(s.time / (T * width[k]));
    n_blk.push_back(std::sqrt(bn));
    E.push_back(s.exchange / (T * width[k]));
    E_blk.push_back(std::sqrt(bE));
    double bu = 0, bT = 0;
    const double um = s.time > 0 ? s.vel / s.time : nan;
    for (Eigen::Index i = 0; i < R; ++i) {
      const auto& r = records[i];
      const auto& t = r.totals[k];
      const bool seen = t.time > 0 && s.time > 0;
      const double w = seen ? t.time / s.time : 0.0;
      wo(i, k) = w;
      vu(i, k) = seen ? t.vel / t.time : 0.0;
      vT(i, k) = seen ? t.vel2 / t.time - vu(i, k) * vu(i, k) : 0.0;
      if (seen) {
        bu += w * w * r.u_err[k] * r.u_err[k];
        bT += w * w * r.T_err[k] * r.T_err[k];
      }
    }
    u.push_back(um);
    Tv.push_back(s.time > 0 ? s.vel2 / s.time - um * um : nan);
    u_blk.push_back(s.time > 0 ? std::sqrt(bu) : nan);
    T_blk.push_back(s.time > 0 ? std::sqrt(bT) : nan);
  }
  auto as_array = [](const std::vector<double>& v) {
    return Eigen::Map<const Eigen::ArrayXd>(v.data(), static_cast<Eigen::Index>(v.size()));
  };
  fill(c.n, n, n_blk, replica_error(vn, wt, as_array(n)));
  fill(c.E, E, E_blk, replica_error(vE, wt, as_array(E)));
  // Unvisited bins have NaN centres; their weights are zero, so only their own error is NaN.
  Eigen::ArrayXd uc = as_array(u), Tc = as_array(Tv);
  uc = uc.isFinite().select(uc, 0.0);
  Tc = Tc.isFinite().select(Tc, 0.0);
  Eigen::ArrayXd ru = replica_error(vu, wo, uc), rT = replica_error(vT, wo, Tc);
  for (std::size_t k = 0; k < K; ++k)
    if (!std::isfinite(u[k])) ru[k] = rT[k] = nan;
  fill(c.u, u, u_blk, ru);
  fill(c.T, Tv, T_blk, rT);
  return c;
}

TargetEstimate target_estimate(const std::vector<Replica>& replicas,
                               const std::string& observable) {
  TargetEstimate est;
  std::vector<ReplicaRecord> recs;
  for (const auto& r : replicas) recs.push_back(make_record(r));
  if (observable == "profile-n") {
    est.converged = true;
    const BinGeometry g = bin_geometry(replicas.front().recorder.profile);
    const Combined c = combine(recs, g.x, g.width);
    est.value = *std::max_element(c.n.value.begin(), c.n.value.end());
    est.error = *std::max_element(c.n.err.begin(), c.n.err.end()) / est.value;
    for (const auto& r : recs) est.converged = est.converged && r.n_converged == r.bins_visited;
    return est;
  }
  // The run's own summary of the window quantity, as its output will hold it: the larger of
  // the blocking and replica errors, converged only where the two agree.
  const bool density = observable == "dilute-n";
  const Summary s = observable_summary(recs, replicas.front().chain.system(),
                                       replicas.front().recorder.profile.bin_width(),
                                       density ? "dilute_n" : "plateau_T");
  est.value = s.value;
  est.error = density ? s.error / s.value : s.error;
  est.converged = s.converged;
  est.reason = s.reason();
  return est;
}

namespace {

// Whether the replica clustered for good at least `after_t0` before where it stands.
bool clustered_before(const Replica& r, double after_t0) {
  const auto s =
      r.recorder.state.record(r.recorder.profile.averaged_time() / r.chain.system().t0());
  return s.clustered && s.time - s.clustering >= after_t0;
}

// Runs job(i) for i = 0..n-1 on `threads` threads; the calling thread calls poll() every
// second meanwhile. The first exception of a job is rethrown here.
template <class Job>
void parallel_for(int n, int threads, const Job& job, const std::function<void()>& poll) {
  std::atomic<int> next{0}, running{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  std::vector<std::thread> pool;
  const int T = std::max(1, std::min(threads, n));
  running = T;
  for (int t = 0; t < T; ++t)
    pool.emplace_back([&] {
      for (int i; (i = next++) < n;) {
        try {
          job(i);
        } catch (...) {
          std::lock_guard<std::mutex> lock(error_mutex);
          if (!error) error = std::current_exception();
        }
      }
      --running;
    });
  while (running > 0) {
    for (int s = 0; s < 20 && running > 0; ++s)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (poll && running > 0) poll();
  }
  for (auto& th : pool) th.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace

EnsembleResult run_ensemble(const EnsembleConfig& cfg, const EnsembleProgress& progress) {
  const auto t_start = std::chrono::steady_clock::now();
  std::vector<Replica> replicas;
  for (int r = 0; r < cfg.replicas; ++r) replicas.emplace_back(cfg.md, cfg.first_replica + r);
  const int R = cfg.replicas;
  std::vector<std::atomic<double>> time_done(R);
  std::vector<std::atomic<std::uint64_t>> collisions_done(R);
  for (int r = 0; r < R; ++r) time_done[r] = 0, collisions_done[r] = 0;
  const double planned =
      cfg.md.transient + (cfg.max_duration > 0 ? cfg.max_duration : cfg.md.duration);
  Checkpointer checkpoints(cfg.checkpoint, R, cfg.first_replica);
  EnsembleStage stage{0, cfg.md.duration};
  if (!cfg.checkpoint.resume.empty()) stage = checkpoints.restore(replicas);
  auto report = [&](const Replica& r) {
    const int i = r.index - cfg.first_replica;
    time_done[i] = r.chain.time();
    collisions_done[i] = r.chain.counters().collisions;
    checkpoints.slice(r, i);
  };
  auto poll = [&] {
    checkpoints.write_if_due(stage);
    if (!progress) return;
    double t = 0, n = 0;
    for (int r = 0; r < R; ++r) t += time_done[r], n += collisions_done[r];
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
    progress(t / (planned * R), n, wall);
  };

  EnsembleResult res;
  res.rounds = stage.rounds;
  try {
    parallel_for(
        R, cfg.threads, [&](int i) { replicas[i].run_transient(report); }, poll);
    double averaging = stage.averaging;
    for (;;) {
      parallel_for(
          R, cfg.threads,
          [&](int i) {
            if (!replicas[i].finished) replicas[i].advance_to(averaging, report);
          },
          poll);
      ++res.rounds;
      if (!(cfg.max_duration > 0)) {
        res.stop_reason = "duration reached";
        break;
      }
      if (cfg.after_clustering_t0 > 0) {
        int finished = 0;
        for (int i = 0; i < R; ++i) {
          Replica& r = replicas[i];
          if (!r.finished && clustered_before(r, cfg.after_clustering_t0)) {
            r.finished = true;
            checkpoints.refresh(r, i);  // a checkpoint must not hold it as still running
          }
          finished += r.finished;
        }
        if (finished == R) {
          res.stop_reason = "every replica clustered and averaged after-clustering beyond it";
          break;
        }
      }
      const bool target = cfg.target_error > 0;
      if (target) {
        res.target = target_estimate(replicas, cfg.observable);
        if (res.target.converged && res.target.error <= cfg.target_error) {
          res.stop_reason = "target error reached";
          break;
        }
      }
      const std::string unmet = !target                ? ""
                                : res.target.converged ? " before the target error"
                                                       : " before the error estimate converged";
      const double next = std::min(2 * averaging, cfg.max_duration);
      if (!(next > averaging * (1 + 1e-12))) {
        res.stop_reason = "max-duration reached" + unmet;
        break;
      }
      if (cfg.max_collisions > 0) {
        // The next round costs what the averaging so far did per unit time.
        double total = 0, averaged = 0;
        for (const auto& r : replicas) {
          total += static_cast<double>(r.chain.counters().collisions);
          averaged += static_cast<double>(r.collisions());
        }
        if (total + averaged * (next - averaging) / averaging > cfg.max_collisions) {
          res.stop_reason = "collision cap reached" + unmet;
          break;
        }
      }
      if (cfg.round_done) cfg.round_done(replicas, res.rounds);
      averaging = next;
      stage = {res.rounds, averaging};
    }
  } catch (const Interrupted&) {
    // Every replica's thread has ended between two events: save them where they stand.
    checkpoints.write_now(replicas, stage);
    throw;
  }
  for (const auto& r : replicas) res.records.push_back(make_record(r));
  res.averaged_time = replicas.front().recorder.profile.averaged_time();
  return res;
}

}  // namespace knudsen::runs
