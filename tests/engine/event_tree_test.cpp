#include "engine/event_tree.h"

#include <random>

#include "approx.h"

using knudsen::engine::EventTree;

TEST_CASE("The event tree always yields the earliest slot, the lowest one on ties", "[engine]") {
  for (int slots : {1, 2, 3, 188, 568}) {
    EventTree tree(slots);
    std::vector<double> t(slots, EventTree::kNever);
    std::mt19937_64 gen(slots);
    for (int step = 0; step < 20000; ++step) {
      // Mostly the three slots of a collision, sometimes a wider range.
      const int k = static_cast<int>(gen() % slots);
      const int reach = step % 7 == 0 ? static_cast<int>(gen() % 9) : 1;
      const int lo = std::max(0, k - reach), hi = std::min(slots - 1, k + reach);
      for (int j = lo; j <= hi; ++j) {
        // Coarse times so that ties are frequent; some slots have no event.
        t[j] = gen() % 5 == 0 ? EventTree::kNever : static_cast<double>(gen() % 50);
        tree.set(j, t[j]);
      }
      tree.settle(lo, hi);
      int best = 0;
      for (int j = 1; j < slots; ++j)
        if (t[j] < t[best]) best = j;
      CAPTURE(slots, step);
      REQUIRE(tree.min_time() == t[best]);
      REQUIRE(tree.min_slot() == best);
    }
  }
}

TEST_CASE("A rebuilt event tree agrees with an updated one", "[engine]") {
  for (int slots : {1, 5, 188}) {
    EventTree updated(slots), rebuilt(slots);
    std::mt19937_64 gen(7 + slots);
    for (int step = 0; step < 5000; ++step) {
      const int k = static_cast<int>(gen() % slots);
      const double t = gen() % 3 == 0 ? EventTree::kNever : static_cast<double>(gen() % 20);
      updated.update(k, t);
      rebuilt.set(k, t);
      if (step % 50 == 0) {
        rebuilt.rebuild();
        CAPTURE(slots, step);
        REQUIRE(rebuilt.min_time() == updated.min_time());
        REQUIRE(rebuilt.min_slot() == updated.min_slot());
      }
    }
  }
}
