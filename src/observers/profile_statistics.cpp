#include "observers/profile_statistics.h"

#include <cmath>
#include <limits>

namespace knudsen::observers {

ProfileStatistics profile_statistics(const ExactProfile& p) {
  ProfileStatistics s;
  const int K = p.bins(), B = p.batch_count();
  const double tb = p.batch_length();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  s.batches = B;
  s.batch_length = tb;
  std::vector<double> zn(B), zE(B);
  std::vector<BinSums> per_batch(B);
  for (int k = 0; k < K; ++k) {
    const double w = p.bin_size(k);
    s.x.push_back(p.bin_lo(k) + 0.5 * w);
    const BinSums tot = p.total(k);
    const double T_all = B * tb;
    for (int b = 0; b < B; ++b) {
      zn[b] = p.batch(b, k).time / (tb * w);
      zE[b] = p.batch(b, k).exchange / (tb * w);
    }
    const BlockingResult rn = blocking_error(zn), rE = blocking_error(zE);
    s.n.push_back(B ? tot.time / (T_all * w) : 0.0);
    s.n_err.push_back(rn.error);
    s.E.push_back(B ? tot.exchange / (T_all * w) : 0.0);
    s.E_err.push_back(rE.error);
    if (!(tot.time > 0)) {
      for (auto* v : {&s.u, &s.u_err, &s.T, &s.T_err}) v->push_back(nan);
      continue;
    }
    for (int b = 0; b < B; ++b) per_batch[b] = p.batch(b, k);
    const VelocityMoments m = velocity_moments(per_batch);
    s.u.push_back(m.u);
    s.u_err.push_back(m.u_err.error);
    s.T.push_back(m.T);
    s.T_err.push_back(m.T_err.error);
    s.T_converged += m.T_err.converged;
    ++s.bins_considered;
    s.n_converged += rn.converged;
    s.E_converged += rE.converged;
  }
  return s;
}

VelocityMoments velocity_moments(const std::vector<BinSums>& per_batch) {
  VelocityMoments m;
  const std::size_t B = per_batch.size();
  long double t0 = 0, t1 = 0, t2 = 0;
  for (const BinSums& x : per_batch) {
    t0 += x.time;
    t1 += x.vel;
    t2 += x.vel2;
  }
  // Means per batch of the three time integrals, and the ratios built from them.
  const double A0 = static_cast<double>(t0 / B), A1 = static_cast<double>(t1 / B),
               A2 = static_cast<double>(t2 / B);
  m.u = A1 / A0;
  m.T = A2 / A0 - m.u * m.u;
  std::vector<double> zu(B), zT(B);
  for (std::size_t b = 0; b < B; ++b) {
    const BinSums& x = per_batch[b];
    // Gradients of u = A1/A0 and T = A2/A0 - (A1/A0)^2 with respect to (A0, A1, A2).
    zu[b] = (x.vel - m.u * x.time) / A0;
    zT[b] = (x.vel2 - 2 * m.u * x.vel + (2 * m.u * m.u - A2 / A0) * x.time) / A0;
  }
  m.u_err = blocking_error(zu);
  m.T_err = blocking_error(zT);
  return m;
}

}  // namespace knudsen::observers
