// Engine speed: collisions per second and nanoseconds per collision of the event loop with every
// observable on (exact binned profiles with batches, E_exch, the x_CM trace), in the paper's
// steady state from a cluster start, after a transient that is not timed; beside it, the floor
// of an event (bench/event_floor.h) and, with --parts, the engine with each observer off, so
// that the cost of each part of an event can be read off in ns. Times are the thread's CPU time,
// which a busy machine inflates less than wall time.
#include <time.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "block_queue.h"
#include "engine/chain.h"
#include "engine/event_tree.h"
#include "event_floor.h"
#include "observers/recorder.h"
#include "plain_tree.h"

namespace {

using namespace knudsen;

double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

struct Case {
  int N;
  double e;
};

engine::System system_of(const Case& c) {
  return engine::System{c.N, 1000.0, 1.0, c.e, 1.0};
}

enum class Part { All, NoTrace, NoBatches, NoSegments, NoExchange, None };

// ns per collision of the engine after a 2000 t0 transient, for `seconds` of CPU time.
double engine_ns(const Case& c, Part part, double seconds, double* per_t0 = nullptr) {
  const engine::System sys = system_of(c);
  engine::Chain chain(sys, 12345);
  chain.init_cluster();
  engine::NullObserver none;
  chain.run_until(2000 * sys.t0(), none);
  chain.flush(none);
  const double start = chain.time();
  // Batches and the trace as a production run of 1e5 t0 has them.
  const double batch = part == Part::NoBatches ? 1e300 : 1e5 * sys.t0() / 1024;
  const double trace = part == Part::NoTrace ? 0 : 1e5 * sys.t0() / 4096;
  observers::Recorder rec(sys.L, sys.d, batch, trace, start);
  using R = observers::Recorder;
  R::Observing<observers::kObserveAll> all{rec};
  R::Observing<observers::kExchange> no_segments{rec};
  R::Observing<observers::kProfile> no_exchange{rec};
  const auto c0 = chain.counters().collisions;
  const double t0 = cpu_seconds();
  double cpu = 0;
  while (cpu < seconds) {
    constexpr std::uint64_t kSlice = 1000000;
    switch (part) {
      case Part::None:
        chain.run_events(kSlice, 1e300, none);
        break;
      case Part::NoSegments:
        chain.run_events(kSlice, 1e300, no_segments);
        break;
      case Part::NoExchange:
        chain.run_events(kSlice, 1e300, no_exchange);
        break;
      default:
        chain.run_events(kSlice, 1e300, all);
    }
    cpu = cpu_seconds() - t0;
  }
  const double n = static_cast<double>(chain.counters().collisions - c0);
  if (per_t0) *per_t0 = n / ((chain.time() - start) / sys.t0());
  return cpu / n * 1e9;
}

// ns per event of the floor with each queue, the best of `rounds` alternated rounds of `events`
// events after a transient of 2000 t0.
struct Floor {
  double plain, tree, blocks, waiting, perfect;
};
Floor floor_ns(const Case& c, std::uint64_t events, int rounds) {
  const engine::System sys = system_of(c);
  using TreeChain = bench::FloorChain<engine::EventTree>;
  TreeChain warm(c.N, c.e, 12345, engine::EventTree(c.N + 1));
  warm.init_cluster(sys.free_length());
  while (warm.now() < 2000 * sys.t0()) warm.run(100000);
  std::vector<std::int32_t> order;
  order.reserve(events);
  TreeChain recorder(c.N, c.e, 1, engine::EventTree(c.N + 1));
  recorder.copy_state(warm);
  recorder.run(events, &order);
  // Runs the recorded events with `queue`; every queue must give the same dynamics, bit for bit,
  // else its time means nothing.
  const auto time_with = [&](auto queue, double& best) {
    bench::FloorChain<decltype(queue)> chain(c.N, c.e, 1, std::move(queue));
    chain.copy_state(warm);
    const double t0 = cpu_seconds();
    chain.run(events);
    best = std::min(best, (cpu_seconds() - t0) / events * 1e9);
    if (chain.now() != recorder.now() || chain.velocity(c.N - 1) != recorder.velocity(c.N - 1)) {
      std::fprintf(stderr, "floor: a queue left the recorded run (N = %d)\n", c.N);
      std::exit(1);
    }
  };
  Floor best{1e300, 1e300, 1e300, 1e300, 1e300};
  for (int r = 0; r < rounds; ++r) {
    time_with(bench::PlainTree(c.N + 1), best.plain);
    time_with(engine::EventTree(c.N + 1), best.tree);
    time_with(bench::BlockQueue(c.N + 1), best.blocks);
    time_with(bench::WaitingReplayQueue(c.N + 1, order), best.waiting);
    time_with(bench::ReplayQueue(c.N + 1, order), best.perfect);
  }
  return best;
}

}  // namespace

// Usage: knudsen-bench-md_engine [SECONDS per measurement, default 1] [--parts]
//   --parts: also the engine with each observer off (ns of each part of an event).
int main(int argc, char** argv) {
  double seconds = 1.0;
  bool parts = false;
  for (int a = 1; a < argc; ++a) {
    if (std::string(argv[a]) == "--parts")
      parts = true;
    else
      seconds = std::atof(argv[a]);
  }
  std::printf(
      "engine speed, one core, CPU time; every observable on, cluster start (%.1f s each)\n"
      "floor (ns per event: three gap updates and finding the next one, no observer), with the\n"
      "tournament tree as it was (bench/plain_tree.h), with the engine's tree, with blocks of 16\n"
      "(bench/block_queue.h), with the next slot known once the new times are made (waiting),\n"
      "and known at once (perfect)\n",
      seconds);
  std::printf("%5s %-7s %9s %8s | %6s %6s %7s %8s %8s %7s\n", "N", "e", "Mcoll/s", "ns/coll",
              "plain", "tree", "blocks", "waiting", "perfect", "per t0");
  for (const Case& c : {Case{20, 0.99}, Case{187, 0.9999}, Case{567, 0.9999}}) {
    double per_t0 = 0;
    const double ns = engine_ns(c, Part::All, seconds, &per_t0);
    const Floor f = floor_ns(c, static_cast<std::uint64_t>(seconds * 1e7), 3);
    std::printf("%5d %-7g %9.2f %8.1f | %6.1f %6.1f %7.1f %8.1f %8.1f %7.0f\n", c.N, c.e, 1e3 / ns,
                ns, f.plain, f.tree, f.blocks, f.waiting, f.perfect, per_t0);
    if (!parts) continue;
    const struct {
      Part part;
      const char* name;
    } offs[] = {{Part::NoTrace, "trace"},
                {Part::NoBatches, "batches"},
                {Part::NoSegments, "profile sums"},
                {Part::NoExchange, "E_exch"},
                {Part::None, "every observer"}};
    for (const auto& o : offs) {
      const double off = engine_ns(c, o.part, seconds);
      std::printf("      without %-15s %6.1f ns/coll (the part: %+5.1f ns)\n", o.name, off,
                  ns - off);
    }
  }
}
