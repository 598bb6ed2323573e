#pragma once
// The MD work-precision benchmark (bench/md_work_precision.cpp) as measurements: how a
// protocol's error falls with its CPU time, and what CPU time one protocol needs to reach
// another's error.
#include <vector>

namespace knudsen::analysis {

// One protocol's runs in order of duration: duration (t0), CPU seconds and the errors of the
// four quantities (n and T over the profile, n and T in the dilute region).
struct WorkPrecisionSeries {
  std::vector<double> dur, cpu, err[4];
};

// Least-squares slope of log(y) against log(x) over the points where both are positive; NaN
// with fewer than two.
double loglog_slope(const std::vector<double>& x, const std::vector<double>& y);

// The CPU time along `sn` (log-log interpolation) at which its error of quantity q falls to
// `target`; NaN if it never does.
double cpu_to_reach(const WorkPrecisionSeries& sn, int q, double target);

}  // namespace knudsen::analysis
