// Engine speed: collisions per second of the event loop with every observable on (exact binned
// profiles with batches, E_exch, the x_CM trace), in the paper's steady state from a cluster
// start, after a transient that is not timed.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "engine/chain.h"
#include "observers/recorder.h"

namespace {

struct Case {
  int N;
  double e;
  double seconds;     // how long to time it
  double events = 0;  // or: exactly this many events (for whole-process A/B timing)
};

void run(const Case& c) {
  using namespace knudsen;
  engine::System sys{c.N, 1000.0, 1.0, c.e, 1.0};
  engine::Chain chain(sys, 12345);
  chain.init_cluster();
  engine::NullObserver none;
  chain.run_until(2000 * sys.t0(), none);
  chain.flush(none);
  const double start = chain.time();
  // Batches and the trace as a production run of 1e5 t0 has them.
  observers::Recorder rec(sys.L, sys.d, 1e5 * sys.t0() / 1024, 1e5 * sys.t0() / 4096, start);
  const auto c0 = chain.counters().collisions;
  const auto w0 = std::chrono::steady_clock::now();
  double wall = 0;
  for (double done = 0; c.events > 0 ? done < c.events : wall < c.seconds;) {
    done += static_cast<double>(chain.run_events(2000000, 1e300, rec));
    wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  }
  const double n = static_cast<double>(chain.counters().collisions - c0);
  std::printf("N = %4d  e = %-7g  %6.2f M collisions/s  (%.3g collisions in %.2f s, %.0f per t0)\n",
              c.N, c.e, n / wall / 1e6, n, wall, n / ((chain.time() - start) / sys.t0()));
}

}  // namespace

// Usage: knudsen-bench-md_engine [SECONDS per case, default 3] | --events E (N = 187 only)
int main(int argc, char** argv) {
  if (argc > 2 && std::string(argv[1]) == "--events") {
    run(Case{187, 0.9999, 0, std::atof(argv[2])});
    return 0;
  }
  const double seconds = argc > 1 ? std::atof(argv[1]) : 3.0;
  std::printf("engine speed, one core, every observable on (time each case: %.1f s)\n", seconds);
  for (const Case& c :
       {Case{20, 0.99, seconds}, Case{187, 0.9999, seconds}, Case{567, 0.9999, seconds}})
    run(c);
}
