#include "engine/collapse_watch.h"

#include <cmath>
#include <cstdio>

namespace knudsen::engine {

CollapseWatch::CollapseWatch(const System& sys)
    : sys_(sys),
      span_(kSpan * sys.t0()),
      limit_(sys.N * sys.epsilon() > 1 ? std::uint64_t{1} << 24 : std::uint64_t{1} << 32) {}

void CollapseWatch::fail(double time) const {
  const double n_eps = sys_.N * sys_.epsilon();
  // The smallest e with N(1 - e^2) < 1.
  const double e_min = sys_.N > 1 ? std::sqrt(1.0 - 1.0 / sys_.N) : 0.0;
  char b[512];
  std::snprintf(b, sizeof b,
                "inelastic collapse at t = %.6g t0: %llu collisions while the simulated time "
                "advanced by less than %g t0 (N*epsilon = N(1-e^2) = %.3g; collapse needs it "
                "of order 1 or more); use the TC model (--tc T, e.g. --tc 1e-6) or a larger e "
                "(N(1-e^2) < 1 needs e > %.6g)",
                time / sys_.t0(), static_cast<unsigned long long>(limit_), kSpan, n_eps, e_min);
  throw InelasticCollapse(b);
}

}  // namespace knudsen::engine
