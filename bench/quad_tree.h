#pragma once
// A candidate for the engine's event queue, measured against its tournament tree by the floor
// benchmark (bench/md_engine.cpp) and not adopted: a four-ary tournament tree whose walk carries
// the updated node in registers and takes its three siblings' minimum apart from it. The siblings
// are not written by the walk, so their minimum does not wait for it: a level costs one compare
// and select on the critical path, for half as many levels as a binary tree. It was slower all
// the same (floor at N = 187: 30.4-31.1 against 26.3-27.0 ns for the engine's tree, three
// alternated rounds; docs/performance.md). Kept so that the comparison can be rerun.
//
// Nodes are ordered by (time, slot) as in engine/event_tree.h, so the root is the earliest event
// with the lowest slot among equal times whatever the order of updates. Node p's children are
// p * 4 .. p * 4 + 3 (the root is 1, the leaves start at 4^depth).
#include <bit>
#include <cstdint>
#include <limits>
#include <vector>

namespace knudsen::bench {

class QuadTree {
 public:
  static constexpr double kNever = std::numeric_limits<double>::infinity();

  explicit QuadTree(int slots = 1) : slots_(slots), leaves_(1) {
    while (leaves_ < static_cast<unsigned>(slots)) leaves_ *= 4;
    key_.assign(2 * leaves_, key_of(kNever));
    slot_.assign(2 * leaves_, 0);
    for (unsigned k = 0; k < leaves_; ++k) slot_[leaves_ + k] = k;
    rebuild();
  }

  int slots() const { return slots_; }
  double time(int slot) const { return time_of(key_[leaves_ + slot]); }
  double min_time() const { return time_of(key_[1]); }
  int min_slot() const { return static_cast<int>(slot_[1]); }

  void set(int slot, double t) { key_[leaves_ + slot] = key_of(t); }
  [[gnu::always_inline]] void settle(int lo, int hi) {
    const unsigned a = leaves_ + lo, b = leaves_ + hi;
    if (hi - lo > 2 || leaves_ == 1) {
      settle_range(a, b);
      return;
    }
    const unsigned pa = a >> 2, pb = b >> 2;
    Order xa = group(a), xb = group(b);
    if (pa == pb) {
      store(pa, xa);
      walk(pa, xa);
      return;
    }
    unsigned na = pa, nb = pb;
    store(na, xa);
    store(nb, xb);
    while ((na >> 2) != (nb >> 2)) {
      xa = earlier(xa, siblings(na));
      xb = earlier(xb, siblings(nb));
      na >>= 2;
      nb >>= 2;
      store(na, xa);
      store(nb, xb);
    }
    const Order x = group(na);
    store(na >> 2, x);
    walk(na >> 2, x);
  }
  void update(int slot, double t) {
    set(slot, t);
    settle(slot, slot);
  }
  void rebuild() {
    for (unsigned level = leaves_ / 4; level >= 1; level /= 4)
      for (unsigned n = level; n < 2 * level; ++n) store(n, group(4 * n));
  }

 private:
  using Order = unsigned __int128;
  Order order_of(unsigned n) const { return (Order{key_[n]} << 64) | slot_[n]; }
  void store(unsigned n, Order o) {
    key_[n] = static_cast<std::uint64_t>(o >> 64);
    slot_[n] = static_cast<std::uint64_t>(o);
  }
  static Order earlier(Order a, Order b) { return b < a ? b : a; }
  // The earliest of the four nodes of n's group.
  Order group(unsigned n) const {
    const unsigned g = n & ~3u;
    return earlier(earlier(order_of(g), order_of(g + 1)),
                   earlier(order_of(g + 2), order_of(g + 3)));
  }
  // The earliest of n's three siblings.
  Order siblings(unsigned n) const {
    const unsigned g = n & ~3u;
    return earlier(earlier(order_of(g | ((n + 1) & 3)), order_of(g | ((n + 2) & 3))),
                   order_of(g | ((n + 3) & 3)));
  }
  [[gnu::always_inline]] void walk(unsigned n, Order x) {
    for (; n > 1; n >>= 2) {
      x = earlier(x, siblings(n));
      store(n >> 2, x);
    }
  }
  void settle_range(unsigned a, unsigned b) {
    for (; a > 1; a >>= 2, b >>= 2)
      for (unsigned n = a >> 2; n <= b >> 2; ++n) store(n, group(4 * n));
  }
  static std::uint64_t key_of(double t) { return std::bit_cast<std::uint64_t>(t); }
  static double time_of(std::uint64_t k) { return std::bit_cast<double>(k); }
  int slots_;
  unsigned leaves_;
  std::vector<std::uint64_t> key_, slot_;
};

}  // namespace knudsen::bench
