#include "runs/jackknife.h"

#include <cmath>
#include <limits>
#include <string>

#include "common/error.h"

namespace knudsen::runs {

std::vector<double> density_without(const MdResult& m, const std::vector<ReplicaRecord>& records,
                                    int left_out) {
  const std::size_t K = m.x.size();
  if (left_out < 0 || left_out >= static_cast<int>(records.size()))
    throw UsageError(m.path + ": no replica " + std::to_string(left_out) + " to leave out");
  double T = 0;
  std::vector<double> all(K, 0.0);
  for (const auto& r : records) {
    if (r.totals.size() != K)
      throw UsageError(m.path + ": replica " + std::to_string(r.index) + " has " +
                       std::to_string(r.totals.size()) + " bins, the profile " + std::to_string(K));
    T += r.averaged_time;
    for (std::size_t k = 0; k < K; ++k) all[k] += r.totals[k].time;
  }
  const ReplicaRecord& out = records[static_cast<std::size_t>(left_out)];
  const double T_rest = T - out.averaged_time;
  if (!(T_rest > 0)) throw UsageError(m.path + ": leaving a replica out leaves no averaging time");
  std::vector<double> n(K);
  for (std::size_t k = 0; k < K; ++k)
    n[k] = all[k] > 0 ? m.n[k] * (all[k] - out.totals[k].time) / all[k] * (T / T_rest) : 0.0;
  return n;
}

ReplicaProfile replica_profile(const MdResult& m, const std::vector<ReplicaRecord>& records,
                               int j) {
  const std::size_t K = m.x.size();
  if (j < 0 || j >= static_cast<int>(records.size()))
    throw UsageError(m.path + ": no replica " + std::to_string(j));
  double T = 0;
  std::vector<observers::BinSums> all(K);
  for (const auto& r : records) {
    if (r.totals.size() != K)
      throw UsageError(m.path + ": replica " + std::to_string(r.index) + " has " +
                       std::to_string(r.totals.size()) + " bins, the profile " + std::to_string(K));
    T += r.averaged_time;
    for (std::size_t k = 0; k < K; ++k) all[k] += r.totals[k];
  }
  const ReplicaRecord& own = records[static_cast<std::size_t>(j)];
  const double per_time = T / own.averaged_time, nan = std::numeric_limits<double>::quiet_NaN();
  const auto variance = [](const observers::BinSums& b) {
    const double u = b.vel / b.time;
    return b.vel2 / b.time - u * u;
  };
  ReplicaProfile p;
  for (std::size_t k = 0; k < K; ++k) {
    const auto &a = all[k], &o = own.totals[k];
    p.n.push_back(a.time > 0 ? m.n[k] * o.time / a.time * per_time : 0.0);
    p.T.push_back(k < m.T.size() && o.time > 0 && a.time > 0 && variance(a) > 0
                      ? m.T[k] * variance(o) / variance(a)
                      : nan);
    p.E.push_back(k < m.E.size() && a.exchange != 0 ? m.E[k] * o.exchange / a.exchange * per_time
                                                    : 0.0);
  }
  return p;
}

std::vector<double> leave_one_out(
    const MdResult& m, const std::vector<ReplicaRecord>& records,
    const std::function<double(const std::vector<double>&)>& estimate) {
  std::vector<double> out;
  for (int j = 0; j < static_cast<int>(records.size()); ++j)
    out.push_back(estimate(density_without(m, records, j)));
  return out;
}

double jackknife_error(const std::vector<double>& v) {
  const double R = static_cast<double>(v.size());
  if (v.size() < 2) return std::numeric_limits<double>::quiet_NaN();
  double mean = 0, ss = 0;
  for (double x : v) mean += x / R;
  for (double x : v) ss += (x - mean) * (x - mean);
  return std::sqrt((R - 1) / R * ss);
}

}  // namespace knudsen::runs
