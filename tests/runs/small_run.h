#pragma once
// The small md run of the tests that need a real result: N = 20 rods, L = 1000 d, e = 0.99,
// T0 = 1, bins of one diameter, a transient of 20 t0 and `duration_t0` of averaging.
#include <cstdint>

#include "runs/ensemble.h"

namespace knudsen::test {

inline runs::EnsembleConfig small_run(int replicas, int threads, double duration_t0 = 200,
                                      std::uint64_t seed = 99) {
  runs::EnsembleConfig e;
  e.md.system = {20, 1000.0, 1.0, 0.99, 1.0};
  e.md.duration = duration_t0 * e.md.system.t0();
  e.md.transient = 20 * e.md.system.t0();
  e.md.seed = seed;
  e.md.bin = 1.0;
  e.md.trace_every = e.md.duration / 256;
  e.replicas = replicas;
  e.threads = threads;
  return e;
}

}  // namespace knudsen::test
