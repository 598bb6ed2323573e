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

// ns per event of the floor with today's tree and with the replayed (perfect) queue, the best
// of `rounds` alternated rounds of `events` events after a transient of 2000 t0.
struct Floor {
  double tree, queue, waiting, perfect;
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
  Floor best{1e300, 1e300, 1e300, 1e300};
  for (int r = 0; r < rounds; ++r) {
    TreeChain tree(c.N, c.e, 1, engine::EventTree(c.N + 1));
    tree.copy_state(warm);
    double t0 = cpu_seconds();
    tree.run(events);
    best.tree = std::min(best.tree, (cpu_seconds() - t0) / events * 1e9);
    bench::FloorChain<bench::BlockQueue> queue(c.N, c.e, 1, bench::BlockQueue(c.N + 1));
    queue.copy_state(warm);
    t0 = cpu_seconds();
    queue.run(events);
    best.queue = std::min(best.queue, (cpu_seconds() - t0) / events * 1e9);
    bench::FloorChain<bench::WaitingReplayQueue> waiting(c.N, c.e, 1,
                                                         bench::WaitingReplayQueue(c.N + 1, order));
    waiting.copy_state(warm);
    t0 = cpu_seconds();
    waiting.run(events);
    best.waiting = std::min(best.waiting, (cpu_seconds() - t0) / events * 1e9);
    bench::FloorChain<bench::ReplayQueue> replay(c.N, c.e, 1, bench::ReplayQueue(c.N + 1, order));
    replay.copy_state(warm);
    t0 = cpu_seconds();
    replay.run(events);
    best.perfect = std::min(best.perfect, (cpu_seconds() - t0) / events * 1e9);
    // The replay must have been the same dynamics, else its time means nothing.
    if (replay.now() != tree.now() || replay.velocity(c.N - 1) != tree.velocity(c.N - 1) ||
        queue.now() != tree.now() || queue.velocity(c.N - 1) != tree.velocity(c.N - 1) ||
        waiting.now() != tree.now()) {
      std::fprintf(stderr, "floor: the replayed run left the recorded one (N = %d)\n", c.N);
      std::exit(1);
    }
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
      "engine's tree, with blocks of 16 (bench/block_queue.h), with the next slot known once the\n"
      "new times are made (waiting), and known at once (perfect)\n",
      seconds);
  std::printf("%5s %-7s %9s %8s | %6s %7s %8s %8s %7s\n", "N", "e", "Mcoll/s", "ns/coll", "tree",
              "blocks", "waiting", "perfect", "per t0");
  for (const Case& c : {Case{20, 0.99}, Case{187, 0.9999}, Case{567, 0.9999}}) {
    double per_t0 = 0;
    const double ns = engine_ns(c, Part::All, seconds, &per_t0);
    const Floor f = floor_ns(c, static_cast<std::uint64_t>(seconds * 1e7), 3);
    std::printf("%5d %-7g %9.2f %8.1f | %6.1f %7.1f %8.1f %8.1f %7.0f\n", c.N, c.e, 1e3 / ns, ns,
                f.tree, f.queue, f.waiting, f.perfect, per_t0);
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
