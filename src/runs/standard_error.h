#pragma once
// The standard error of a mean over independent replicas: the replicas' sample standard
// deviation over sqrt(R). Independent replicas are the one estimate of an error that assumes
// nothing of the correlations inside a run, so every statistic over replicas uses this one.
#include <vector>

namespace knudsen::runs {

// sqrt(sum_j (v_j - mean)^2 / ((R - 1) R)); NaN with fewer than two values.
double standard_error(const std::vector<double>& values);

}  // namespace knudsen::runs
