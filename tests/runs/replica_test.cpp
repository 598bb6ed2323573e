#include "runs/replica.h"

#include <gsl/gsl_cdf.h>

#include <algorithm>
#include <cmath>

#include "approx.h"
#include "observers/profile_statistics.h"

using namespace knudsen;
using knudsen::test::approx;

namespace {

runs::MdConfig config(int N, double L, double d, double e, double duration_t0, std::uint64_t seed) {
  runs::MdConfig c;
  c.system = {N, L, d, e, 1.0};
  c.duration = duration_t0 * c.system.t0();
  c.seed = seed;
  c.bin = d;
  c.trace_every = c.duration / 4096;
  return c;
}

// The exact one-body density of N hard rods in [0, L] at equilibrium, averaged over [a, b].
// Rods map onto N independent uniform points in [0, L - N d] (sorted); rod i's centre is the
// i-th order statistic plus d/2 + i d, and the i-th order statistic of N uniforms is
// Beta(i + 1, N - i) distributed.
double hard_rod_density(int N, double L, double d, double a, double b) {
  const double lf = L - N * d;
  double mass = 0;
  for (int i = 0; i < N; ++i) {
    const double o = 0.5 * d + i * d;
    auto F = [&](double x) {
      return gsl_cdf_beta_P(std::clamp((x - o) / lf, 0.0, 1.0), i + 1, N - i);
    };
    mass += F(b) - F(a);
  }
  return mass / (b - a);
}

}  // namespace

TEST_CASE("At e = 1 the rods are in equilibrium at the wall temperature", "[runs][physics]") {
  // Dense enough (free length 5 d for 10 rods) for the layering at the walls to be pronounced,
  // with bins of d/4.
  runs::MdConfig c = config(10, 15.0, 1.0, 1.0, 20000, 2024);
  c.init = "homogeneous";
  c.bin = 0.25;
  const runs::Replica run = runs::run_md(c);
  const auto st = observers::profile_statistics(run.recorder.profile);
  double chi2 = 0, contrast = 0;
  int visited = 0;
  for (size_t k = 0; k < st.x.size(); ++k) {
    const double lo = k * c.bin, exact = hard_rod_density(10, 15.0, 1.0, lo, lo + c.bin);
    contrast = std::max(contrast, exact);
    INFO("bin " << k << " x = " << st.x[k] << ": n = " << st.n[k] << " +- " << st.n_err[k]
                << ", exact " << exact << "; T = " << st.T[k] << " +- " << st.T_err[k]);
    if (exact == 0) {  // beyond the reach of the rods' centres
      CHECK(st.n[k] == 0);
      continue;
    }
    const double z = (st.n[k] - exact) / st.n_err[k];
    CHECK(std::fabs(z) < 5);
    CHECK(std::fabs(st.T[k] - 1.0) < 5 * st.T_err[k]);
    chi2 += z * z;
    ++visited;
  }
  const double K = visited;
  INFO("chi^2 per bin " << chi2 / K << ", peak density " << contrast);
  // The error bars are neither too small nor far too large.
  CHECK(chi2 / K < 2.0);
  CHECK(chi2 / K > 0.3);
  // The layering is really there: the density peaks well above its mean N / L.
  CHECK(contrast > 1.5 * 10 / 15.0);
}

TEST_CASE("The time-averaged density integrates to N to round-off", "[runs]") {
  for (auto [N, d, e] : {std::tuple{1, 1.0, 0.9}, std::tuple{2, 1.0, 0.99},
                         std::tuple{20, 1.0, 0.99}, std::tuple{20, 0.0, 0.99}}) {
    runs::MdConfig c = config(N, 1000.0, d, e, 200, 5);
    c.bin = 1.0;
    const runs::Replica run = runs::run_md(c);
    const auto st = observers::profile_statistics(run.recorder.profile);
    double integral = 0;
    for (size_t k = 0; k < st.n.size(); ++k) integral += st.n[k] * run.recorder.profile.bin_size(k);
    CAPTURE(N, d, e, integral);
    CHECK(integral == approx(N, 1e-10));
  }
}

TEST_CASE("The paper's steady state: one rod commutes between the hot wall and the cluster",
          "[runs][physics]") {
  // N = 187, e = 0.9999, L = 1000 d, from a cluster start.
  runs::MdConfig c = config(187, 1000.0, 1.0, 0.9999, 3000, 11);
  c.transient = 200 * c.system.t0();
  const runs::Replica run = runs::run_md(c);
  const auto st = observers::profile_statistics(run.recorder.profile);

  SECTION("the density next to the hot wall is one rod in the length its centre can sweep") {
    // With the cluster close packed, rod 1's centre ranges over [d/2, L - (N - 1) d - d/2], a
    // length L - N d. The paper writes 1/(L/d - (N - 1)); the two differ by 0.12% here, below
    // this run's error, and long runs (the report's dilute-density table) favour L - N d.
    // Average over x < 200 d, with the error of the average from the same blocking analysis.
    std::vector<double> series(st.batches, 0.0);
    const auto& p = run.recorder.profile;
    for (int b = 0; b < st.batches; ++b)
      for (int k = 0; k < 200; ++k) series[b] += p.batch(b, k).time / (p.batch_length() * 200.0);
    const auto r = observers::blocking_error(series);
    const double expected = 1.0 / (1000.0 - 187.0);
    INFO("dilute density " << r.mean << " +- " << r.error << " (converged " << r.converged
                           << "), expected " << expected);
    CHECK(std::fabs(r.mean - expected) < 4 * r.error);
    CHECK(r.error < 0.02 * expected);
  }
  SECTION("the centre of mass of the cluster never exceeds L - d (N - 1) / 2") {
    const double bound = c.system.max_x_cm();
    const double top =
        *std::max_element(run.recorder.trace_x_cm.begin(), run.recorder.trace_x_cm.end());
    INFO("max x_CM " << top << ", bound " << bound);
    CHECK(top <= bound * (1 + 1e-12));
    CHECK(top > bound - 5.0);
  }
  SECTION("energy is exchanged only at the cluster, most at its edge") {
    const int edge = 1000 - 186;
    int peak = 0;
    for (int k = 0; k < 1000; ++k)
      if (st.E[k] > st.E[peak]) peak = k;
    double dilute = 0;
    for (int k = 0; k < 600; ++k) dilute = std::max(dilute, std::fabs(st.E[k]));
    INFO("E_exch peaks at x = " << st.x[peak] << " with " << st.E[peak] << " +- " << st.E_err[peak]
                                << "; cluster edge at " << edge
                                << "; max |E_exch| in x < 600: " << dilute);
    CHECK(std::abs(peak - edge) <= 10);
    CHECK(st.E[peak] > 10 * st.E_err[peak]);
    CHECK(dilute < 1e-3 * st.E[peak]);
  }
}

TEST_CASE("The same seed gives the same run bit for bit", "[runs]") {
  runs::MdConfig c = config(20, 1000.0, 1.0, 0.99, 100, 77);
  const runs::Replica a = runs::run_md(c), b = runs::run_md(c);
  REQUIRE(a.chain.counters().collisions == b.chain.counters().collisions);
  for (int i = 0; i < 20; ++i) CHECK(a.chain.velocity(i) == b.chain.velocity(i));
  for (int k = 0; k < a.recorder.profile.bins(); ++k)
    CHECK(a.recorder.profile.total(k).time == b.recorder.profile.total(k).time);
  c.seed = 78;
  const runs::Replica other = runs::run_md(c);
  CHECK(other.chain.counters().collisions != a.chain.counters().collisions);
}

TEST_CASE("A replica's fingerprint at the transient's end names its state, whatever follows",
          "[runs]") {
  runs::MdConfig c = config(20, 1000.0, 1.0, 0.99, 100, 77);
  c.transient = 30 * c.system.t0();
  const runs::Replica a = runs::run_md(c);
  SECTION("a run averaging ten times longer has the same fingerprint at the transient's end") {
    runs::MdConfig longer = c;
    longer.duration *= 10;
    const runs::Replica b = runs::run_md(longer);
    CHECK(a.fingerprint_transient == b.fingerprint_transient);
    CHECK(a.chain.fingerprint() != b.chain.fingerprint());
  }
  SECTION("a transient one t0 longer, or another seed, has another") {
    runs::MdConfig later = c, seeded = c;
    later.transient += c.system.t0();
    seeded.seed = 78;
    CHECK(runs::run_md(later).fingerprint_transient != a.fingerprint_transient);
    CHECK(runs::run_md(seeded).fingerprint_transient != a.fingerprint_transient);
  }
}

TEST_CASE("A resumed replica's CPU seconds count the work before the checkpoint", "[runs]") {
  runs::MdConfig c = config(187, 1000.0, 1.0, 0.9999, 200, 5);
  c.transient = 20 * c.system.t0();
  runs::Replica a(c, 0);
  int slices = 0;
  double at_last_slice = -1;
  StateWriter w;
  // Checkpoints are taken at slice ends, as the ensemble's progress callback takes them.
  a.run_transient([&](const runs::Replica& r) {
    CHECK(r.cpu_seconds >= at_last_slice);
    at_last_slice = r.cpu_seconds;
    if (++slices == 150) r.save(w);
  });
  REQUIRE(slices > 150);
  REQUIRE(a.cpu_seconds > 0);
  CHECK(a.cpu_seconds == a.cpu_seconds_transient);
  runs::Replica b(c, 0);
  StateReader in(w.bytes());
  b.load(in);
  INFO("CPU at the checkpoint " << b.cpu_seconds << " s, at the transient's end " << a.cpu_seconds
                                << " s");
  CHECK(b.cpu_seconds > 0);
  CHECK(b.cpu_seconds <= a.cpu_seconds);
  CHECK(b.cpu_seconds_transient == b.cpu_seconds);
  const double resumed = b.cpu_seconds;
  b.run_transient();
  b.advance_to(c.duration);
  CHECK(b.cpu_seconds > resumed);
  CHECK(b.cpu_seconds_transient <= b.cpu_seconds);
  CHECK(b.chain.fingerprint() == runs::run_md(c).chain.fingerprint());
}

TEST_CASE("Snapshot sampling agrees with the exact averages, with larger error bars",
          "[runs][physics]") {
  // The paper's protocol, at e = 1 where the exact density is known. Snapshots draw no random
  // numbers, so both runs follow the same trajectory and the snapshot estimate is the exact one
  // plus sampling noise.
  runs::MdConfig c = config(10, 15.0, 1.0, 1.0, 5000, 31);
  c.init = "homogeneous";
  c.bin = 0.5;
  const auto exact_run = runs::run_md(c);
  c.snapshot_every = 0.02 * c.system.t0();
  const auto snap_run = runs::run_md(c);
  const auto ex = observers::profile_statistics(exact_run.recorder.profile);
  const auto sn = observers::profile_statistics(snap_run.recorder.profile);
  double chi2 = 0, err_exact = 0, err_snap = 0;
  int bins = 0;
  for (size_t k = 0; k < sn.x.size(); ++k) {
    const double lo = k * c.bin, exact = hard_rod_density(10, 15.0, 1.0, lo, lo + c.bin);
    if (exact == 0) continue;
    const double z = (sn.n[k] - exact) / sn.n_err[k];
    INFO("bin " << k << ": snapshots " << sn.n[k] << " +- " << sn.n_err[k] << ", exact " << exact);
    CHECK(std::fabs(z) < 5);
    chi2 += z * z;
    err_exact += ex.n_err[k];
    err_snap += sn.n_err[k];
    ++bins;
  }
  INFO("chi^2 per bin " << chi2 / bins << ", summed errors: exact " << err_exact << ", snapshots "
                        << err_snap);
  CHECK(chi2 / bins < 2.0);
  CHECK(snap_run.chain.counters().collisions == exact_run.chain.counters().collisions);
  CHECK(err_snap > err_exact);
}

TEST_CASE(
    "What a run leaves out of \"observe\" is zero, and the rest is the same bits as a full run",
    "[runs]") {
  runs::MdConfig c = config(40, 200.0, 1.0, 0.999, 300, 11);
  c.transient = 20 * c.system.t0();
  const runs::Replica with_trace = runs::run_md(c);
  // The trace's samples flush every rod's flight into the profile, which splits flights there:
  // with the trace off the profile is the same up to round-off, not the same bits.
  c.observe = observers::kProfile | observers::kExchange;
  const runs::Replica without_trace = runs::run_md(c);
  for (unsigned observe : {0u, 1u, 2u, 3u, 4u, 5u, 6u}) {
    c.observe = observe;
    const runs::Replica part = runs::run_md(c);
    const runs::Replica& all = (observe & observers::kTrace) ? with_trace : without_trace;
    CAPTURE(observe);
    // The dynamics does not depend on what is watched.
    REQUIRE(part.chain.time() == all.chain.time());
    REQUIRE(part.chain.counters().collisions == all.chain.counters().collisions);
    const auto& p = part.recorder.profile;
    REQUIRE(p.batch_count() == all.recorder.profile.batch_count());
    for (int b = 0; b < p.batch_count(); ++b)
      for (int k = 0; k < p.bins(); ++k) {
        const observers::BinSums &x = p.batch(b, k), &y = all.recorder.profile.batch(b, k);
        const bool profile = observe & observers::kProfile;
        const bool exchange = observe & observers::kExchange;
        CHECK(x.time == (profile ? y.time : 0.0));
        CHECK(x.vel2 == (profile ? y.vel2 : 0.0));
        CHECK(x.exchange == (exchange ? y.exchange : 0.0));
      }
    if (observe & observers::kTrace) {
      CHECK(part.recorder.trace_x_cm == with_trace.recorder.trace_x_cm);
    } else {
      CHECK(part.recorder.trace_x_cm.empty());
    }
  }
  CHECK(!with_trace.recorder.trace_x_cm.empty());
}
