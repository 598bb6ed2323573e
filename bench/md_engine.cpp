// Engine speed: collisions per second and nanoseconds per collision of the event loop with every
// observable on (exact binned profiles with batches, E_exch, the x_CM trace), in the paper's
// steady state from a cluster start, after a transient that is not timed; beside it, the floor
// of an event (bench/event_floor.h) and, with --parts, the engine with each observer off, so
// that the cost of each part of an event can be read off in ns. Times are the thread's CPU time,
// which a busy machine inflates less than wall time.
//
// With --count the program instead does one fixed piece of work and prints how many collisions
// it made, for bench/instructions.sh, which counts its instructions under callgrind at two sizes
// and divides the difference by the difference of collisions: instructions per collision, exact
// and unaffected by the machine's load.
#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "block_queue.h"
#include "engine/chain.h"
#include "engine/event_tree.h"
#include "event_floor.h"
#include "observers/recorder.h"
#include "plain_tree.h"
#include "quad_tree.h"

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
  double plain, tree, quad, blocks, waiting, perfect;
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
  Floor best{1e300, 1e300, 1e300, 1e300, 1e300, 1e300};
  for (int r = 0; r < rounds; ++r) {
    time_with(bench::PlainTree(c.N + 1), best.plain);
    time_with(engine::EventTree(c.N + 1), best.tree);
    time_with(bench::QuadTree(c.N + 1), best.quad);
    time_with(bench::BlockQueue(c.N + 1), best.blocks);
    time_with(bench::WaitingReplayQueue(c.N + 1, order), best.waiting);
    time_with(bench::ReplayQueue(c.N + 1, order), best.perfect);
  }
  return best;
}

// A queue that passes everything to the engine's tree and logs the updates, for replaying them.
class LoggingTree {
 public:
  struct Update {
    std::int32_t lo, hi;  // the settled range; lo < 0: a rebuild from snapshot hi
    std::int32_t slot[3];
    double t[3];  // the times set in it
  };
  struct Log {
    std::vector<Update> updates;
    std::vector<std::vector<double>> snapshots;  // every slot's time, at each rebuild
  };
  LoggingTree(int slots, Log& log) : tree_(slots), log_(log) {}
  void set(int slot, double t) {
    tree_.set(slot, t);
    if (count_ < 3) {
      pending_.slot[count_] = slot;
      pending_.t[count_] = t;
    }
    ++count_;
  }
  void settle(int lo, int hi) {
    tree_.settle(lo, hi);
    pending_.lo = lo;
    pending_.hi = hi;
    log_.updates.push_back(pending_);
    count_ = 0;
  }
  void rebuild() {
    tree_.rebuild();
    std::vector<double> times(tree_.slots());
    for (int k = 0; k < tree_.slots(); ++k) times[k] = tree_.time(k);
    log_.updates.push_back(Update{-1, static_cast<std::int32_t>(log_.snapshots.size()), {}, {}});
    log_.snapshots.push_back(std::move(times));
    count_ = 0;
  }
  int min_slot() const { return tree_.min_slot(); }
  double min_time() const { return tree_.min_time(); }
  const engine::EventTree& tree() const { return tree_; }

 private:
  engine::EventTree tree_;
  Log& log_;
  Update pending_{};
  int count_ = 0;
};

// The collisions counted for bench/instructions.sh, after a transient of 10 t0 from a cluster
// start (the same work at both sizes, so it cancels):
//   engine: the chain with no observer for `amount` t0;
//   tree: the tree's updates of a floor run of 3 10^5 events, logged once and replayed `amount`
//         times into the tree (the log's reading costs a few instructions per event).
std::uint64_t count_run(const std::string& what, const Case& c, double amount) {
  const engine::System sys = system_of(c);
  if (what == "engine") {
    engine::Chain chain(sys, 1);
    chain.init_cluster();
    engine::NullObserver none;
    chain.run_until(10 * sys.t0(), none);
    const auto c0 = chain.counters().collisions;
    chain.run_until(chain.time() + amount * sys.t0(), none);
    return chain.counters().collisions - c0;
  }
  if (what != "tree") {
    std::fprintf(stderr, "--count: engine or tree, not %s\n", what.c_str());
    std::exit(2);
  }
  LoggingTree::Log log;
  bench::FloorChain<LoggingTree> chain(c.N, c.e, 1, LoggingTree(c.N + 1, log));
  chain.init_cluster(sys.free_length());
  while (chain.now() < 10 * sys.t0()) chain.run(100000);
  log = {};
  const engine::EventTree start = chain.queue().tree();
  constexpr std::uint64_t kEvents = 300000;
  chain.run(kEvents);
  std::uint64_t collisions = 0, slots = 0;
  for (const auto& u : log.updates) collisions += u.hi - u.lo == 2;
  for (int r = 0; r < static_cast<int>(amount); ++r) {
    engine::EventTree tree = start;
    for (const auto& u : log.updates) {
      if (u.lo < 0) {
        const std::vector<double>& times = log.snapshots[u.hi];
        for (int k = 0; k < tree.slots(); ++k) tree.set(k, times[k]);
        tree.rebuild();
        continue;
      }
      for (int m = 0; m <= u.hi - u.lo; ++m) tree.set(u.slot[m], u.t[m]);
      tree.settle(u.lo, u.hi);
      slots += static_cast<std::uint64_t>(tree.min_slot());
    }
  }
  if (slots == 0) std::fprintf(stderr, "tree: no event left slot 0\n");
  return collisions * static_cast<std::uint64_t>(amount);
}

[[noreturn]] void usage_error(const std::string& what) {
  std::fprintf(stderr,
               "knudsen-bench-md_engine: %s (usage: [SECONDS > 0] [--parts], or --count "
               "engine|tree N e AMOUNT)\n",
               what.c_str());
  std::exit(2);
}

// A positive finite number, or a usage error that names the argument.
double positive_number(const char* name, const char* text) {
  char* end = nullptr;
  const double x = std::strtod(text, &end);
  if (end == text || *end != '\0' || !(x > 0) || !std::isfinite(x))
    usage_error(std::string(name) + " must be a positive number, not '" + text + "'");
  return x;
}

}  // namespace

// Usage: knudsen-bench-md_engine [SECONDS per measurement, default 1] [--parts]
//   --parts: also the engine with each observer off (ns of each part of an event).
//        knudsen-bench-md_engine --count engine|tree N e AMOUNT (see count_run)
int main(int argc, char** argv) {
  if (argc >= 2 && std::string(argv[1]) == "--count") {
    if (argc != 6) usage_error("--count takes four arguments: engine|tree N e AMOUNT");
    const Case c{static_cast<int>(positive_number("N", argv[3])), positive_number("e", argv[4])};
    if (c.N != positive_number("N", argv[3]) || c.N < 2)
      usage_error("N must be a whole number of at least 2");
    if (c.e > 1) usage_error("e must be in (0, 1]");
    std::printf("%llu\n", static_cast<unsigned long long>(
                              count_run(argv[2], c, positive_number("AMOUNT", argv[5]))));
    return 0;
  }
  double seconds = 1.0;
  bool parts = false;
  for (int a = 1; a < argc; ++a) {
    if (std::string(argv[a]) == "--parts")
      parts = true;
    else
      seconds = positive_number("SECONDS", argv[a]);
  }
  std::printf(
      "engine speed, one core, CPU time; every observable on, cluster start (%.1f s each)\n"
      "floor (ns per event: three gap updates and finding the next one, no observer), with the\n"
      "tournament tree as it was (bench/plain_tree.h), with the engine's tree, with a four-ary\n"
      "tree carrying its node (bench/quad_tree.h), with blocks of 16\n"
      "(bench/block_queue.h), with the next slot known once the new times are made (waiting),\n"
      "and known at once (perfect)\n",
      seconds);
  std::printf("%5s %-7s %9s %8s | %6s %6s %6s %7s %8s %8s %7s\n", "N", "e", "Mcoll/s", "ns/coll",
              "plain", "tree", "quad", "blocks", "waiting", "perfect", "per t0");
  for (const Case& c : {Case{20, 0.99}, Case{187, 0.9999}, Case{567, 0.9999}}) {
    double per_t0 = 0;
    const double ns = engine_ns(c, Part::All, seconds, &per_t0);
    const Floor f = floor_ns(c, static_cast<std::uint64_t>(seconds * 1e7), 3);
    std::printf("%5d %-7g %9.2f %8.1f | %6.1f %6.1f %6.1f %7.1f %8.1f %8.1f %7.0f\n", c.N, c.e,
                1e3 / ns, ns, f.plain, f.tree, f.quad, f.blocks, f.waiting, f.perfect, per_t0);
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
