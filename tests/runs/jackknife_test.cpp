// The jackknife over replicas: the profile without one replica in two unit systems, and C's
// replica error against the spread of C fitted on independent synthetic runs.
#include "runs/jackknife.h"

#include <cmath>
#include <random>

#include "approx.h"
#include "models/fit_c.h"
#include "models/hydro_fixtures.h"

using namespace knudsen;
using knudsen::test::approx;

namespace {
// An md result of `profiles.size()` replicas on bins of width w (in d), each averaging T, whose
// replica i has the density profiles[i][k] (in 1/d) in bin k (its averaging time 1, 2, 3, ...
// times T); widths and positions in units of d.
struct Run {
  runs::MdResult m;
  std::vector<runs::ReplicaRecord> records;
};
Run run_of(const std::vector<std::vector<double>>& profiles, double w, double d, double T) {
  Run r;
  const std::size_t K = profiles.front().size();
  r.m.sys = {187, 1000 * d, d, 0.99, 1};
  r.m.n.assign(K, 0.0);
  for (std::size_t k = 0; k < K; ++k) r.m.x.push_back((k + 0.5) * w);
  for (std::size_t i = 0; i < profiles.size(); ++i) {
    runs::ReplicaRecord rec;
    rec.index = static_cast<int>(i);
    rec.averaged_time = T * (1 + i);  // unequal lengths: the shares must follow the times
    for (std::size_t k = 0; k < K; ++k) {
      // The raw time integral: density (1/length) times time times width (length).
      rec.totals.push_back({profiles[i][k] / d * rec.averaged_time * w * d, 0, 0, 0});
      r.m.n[k] += rec.totals.back().time;
    }
    r.records.push_back(rec);
  }
  double Tall = 0;
  for (const auto& rec : r.records) Tall += rec.averaged_time;
  for (auto& n : r.m.n) n = n / (Tall * w * d) * d;  // merged, in the paper's units 1/d
  return r;
}
}  // namespace

TEST_CASE("The profile without a replica is the merge of the others, in any unit system",
          "[runs]") {
  const double d = GENERATE(1.0, 0.25);
  CAPTURE(d);
  const std::vector<std::vector<double>> p = {{0.1, 0.5, 1.0}, {0.3, 0.2, 0.9}, {0.0, 0.4, 1.0}};
  const Run r = run_of(p, 2.0, d, 10.0);
  for (int j = 0; j < 3; ++j) {
    const auto n = runs::density_without(r.m, r.records, j);
    for (std::size_t k = 0; k < 3; ++k) {
      double num = 0, den = 0;
      for (int i = 0; i < 3; ++i)
        if (i != j) num += p[i][k] * r.records[i].averaged_time, den += r.records[i].averaged_time;
      CAPTURE(j, k);
      CHECK(n[k] == approx(num / den, 1e-12, 1e-15));
    }
  }
}

TEST_CASE("A replica's own profile is its share of the merged one", "[runs]") {
  const std::vector<std::vector<double>> p = {{0.1, 0.5, 1.0}, {0.3, 0.2, 0.9}, {0.0, 0.4, 1.0}};
  const Run r = run_of(p, 2.0, 0.5, 10.0);
  for (int j = 0; j < 3; ++j) {
    const auto own = runs::replica_profile(r.m, r.records, j);
    for (std::size_t k = 0; k < 3; ++k) {
      CAPTURE(j, k);
      CHECK(own.n[k] == approx(p[j][k], 1e-12, 1e-15));
    }
  }
}

TEST_CASE("The jackknife error of a mean is the standard error of the mean", "[runs]") {
  // For theta = the mean, the leave-one-out values are (R mean - x_j) / (R - 1).
  const std::vector<double> x = {1, 2, 4, 5};
  std::vector<double> loo;
  for (double xj : x) loo.push_back((12 - xj) / 3);
  CHECK(runs::jackknife_error(loo) == approx(std::sqrt(10.0 / 3 / 4), 1e-12));
  CHECK(std::isnan(runs::jackknife_error({1.0})));
}

TEST_CASE("C's replica error matches the spread of C over independent runs", "[runs][fit]") {
  // Each synthetic run has R = 6 replicas whose profiles are the closed form at C_i = 20
  // exp(0.15 g_i), g standard normal: a known scatter of the cluster's shape between replicas.
  // Over 12 runs, the mean jackknife variance must match the variance of the fitted C itself.
  const auto pb = test::problem(50, 200, 0.999, 0.0);
  std::vector<double> edges;
  for (int i = 0; i <= 40; ++i) edges.push_back(5.0 * i);
  std::mt19937_64 rng(2024);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> fitted, jack_var;
  for (int trial = 0; trial < 12; ++trial) {
    std::vector<std::vector<double>> profiles;
    for (int i = 0; i < 6; ++i) {
      auto q = pb;
      q.C = 20 * std::exp(0.15 * g(rng));
      profiles.push_back(models::bin_averaged_density(q, edges));
    }
    const Run r = run_of(profiles, 5.0, 1.0, 1.0);
    auto fit = [&](const std::vector<double>& n) {
      return models::fit_C(pb, {r.m.x, n, std::vector<double>(n.size(), 1.0)},
                           models::FitWeights::Uniform)
          .C;
    };
    fitted.push_back(fit(r.m.n));
    const double e = runs::jackknife_error(runs::leave_one_out(r.m, r.records, fit));
    jack_var.push_back(e * e);
  }
  double mean = 0, var = 0, jack = 0;
  for (double c : fitted) mean += c / fitted.size();
  for (double c : fitted) var += (c - mean) * (c - mean) / (fitted.size() - 1);
  for (double v : jack_var) jack += v / jack_var.size();
  CAPTURE(mean, var, jack);
  CHECK(jack / var > 0.4);
  CHECK(jack / var < 2.5);
}
