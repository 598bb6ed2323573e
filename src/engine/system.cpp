#include "engine/system.h"

#include <cmath>

#include "common/error.h"

namespace knudsen::engine {
namespace {

void check_rod_count(long long N) {
  require(N >= 1 && N <= 100000000, "N", "an integer in [1, 1e8]", std::to_string(N));
}

}  // namespace

double System::t0() const {
  return L / std::sqrt(T0);
}

void System::validate() const {
  const auto s = to_text;
  check_rod_count(N);
  require(std::isfinite(d) && d >= 0, "d", ">= 0 (d = 0: point particles)", s(d));
  require(std::isfinite(L) && L > 0, "L", "> 0", s(L));
  require(N * d < L, "L", "> N*d (the rods must fit with room to move)",
          s(L) + " with N*d = " + s(N * d));
  require(std::isfinite(e) && e > 0 && e <= 1, "e", "in (0, 1]", s(e));
  require(std::isfinite(T0) && T0 > 0, "T0", "> 0", s(T0));
}

System System::checked(long long N, double L, double d, double e, double T0) {
  check_rod_count(N);
  const System s{static_cast<int>(N), L, d, e, T0};
  s.validate();
  return s;
}

}  // namespace knudsen::engine
