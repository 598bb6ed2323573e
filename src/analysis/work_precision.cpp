#include "analysis/work_precision.h"

#include <cmath>

namespace knudsen::analysis {

double loglog_slope(const std::vector<double>& x, const std::vector<double>& y) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int k = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!(x[i] > 0 && y[i] > 0)) continue;
    const double lx = std::log(x[i]), ly = std::log(y[i]);
    sx += lx, sy += ly, sxx += lx * lx, sxy += lx * ly, ++k;
  }
  return k < 2 ? NAN : (k * sxy - sx * sy) / (k * sxx - sx * sx);
}

double cpu_to_reach(const WorkPrecisionSeries& sn, int q, double target) {
  for (std::size_t i = 0; i < sn.dur.size(); ++i) {
    if (sn.err[q][i] > target) continue;
    if (i == 0) return sn.cpu[0];
    const double f =
        std::log(sn.err[q][i - 1] / target) / std::log(sn.err[q][i - 1] / sn.err[q][i]);
    return std::exp(std::log(sn.cpu[i - 1]) + f * std::log(sn.cpu[i] / sn.cpu[i - 1]));
  }
  return NAN;
}

}  // namespace knudsen::analysis
