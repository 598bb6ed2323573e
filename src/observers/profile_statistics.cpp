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
  std::vector<double> zn(B), zu(B), zT(B), zE(B);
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
    // Means per batch of the three time integrals, and the ratios built from them.
    const double A0 = tot.time / B, A1 = tot.vel / B, A2 = tot.vel2 / B;
    const double u = A1 / A0, T = A2 / A0 - u * u;
    for (int b = 0; b < B; ++b) {
      const BinSums& x = p.batch(b, k);
      // Gradients of u = A1/A0 and T = A2/A0 - (A1/A0)^2 with respect to (A0, A1, A2).
      zu[b] = (x.vel - u * x.time) / A0;
      zT[b] = (x.vel2 - 2 * u * x.vel + (2 * u * u - A2 / A0) * x.time) / A0;
    }
    const BlockingResult ru = blocking_error(zu), rT = blocking_error(zT);
    s.u.push_back(u);
    s.u_err.push_back(ru.error);
    s.T.push_back(T);
    s.T_err.push_back(rT.error);
    ++s.bins_considered;
    s.n_converged += rn.converged;
    s.T_converged += rT.converged;
    s.E_converged += rE.converged;
  }
  return s;
}

}  // namespace knudsen::observers
