#pragma once
// Claims made by hand for the tests of the rule and of the claims table: a measured value with
// its error against an interval, without the data behind it.
#include <string>
#include <utility>
#include <vector>

#include "analysis/claims.h"

namespace knudsen::test {

inline analysis::Claim claim(double v, double s, double lo, double hi, bool converged = true) {
  analysis::Claim c;
  c.value = v;
  c.error = s;
  c.lo = lo;
  c.hi = hi;
  c.converged = converged;
  return c;
}

// A claim whose error is not converged, with these replica values.
inline analysis::Claim unconverged(std::vector<double> replicas, double lo, double hi) {
  analysis::Claim c = claim(0.0, 1.0, lo, hi, false);
  c.replicas = std::move(replicas);
  return c;
}

// One claim ("onerod") judged in one scene per value, each value +- 0.0005 against [0, 0.01].
inline std::vector<analysis::Claim> scene_rows(const std::vector<double>& values) {
  std::vector<analysis::Claim> out;
  for (std::size_t i = 0; i < values.size(); ++i) {
    analysis::Claim c = claim(values[i], 0.0005, 0.0, 0.01);
    c.group = "onerod";
    c.scene = "scene" + std::to_string(i);
    c.key = c.group + "-" + c.scene;
    out.push_back(c);
  }
  return out;
}

}  // namespace knudsen::test
