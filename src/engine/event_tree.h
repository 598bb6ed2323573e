#pragma once
// A tournament tree over a fixed set of event slots: each slot holds the time of its next event
// (+inf for none) and the root holds the earliest. In the chain there is exactly one candidate
// event per gap (N + 1 slots: hot wall, N - 1 neighbour pairs, right wall), and an event changes
// at most three adjacent slots, so updates are a set of leaves followed by a walk to the root.
//
// Why the walk is written as it is: the next event cannot start before the root is known, so the
// walk's latency, not its work, is the cost. A walk that re-reads both children of each node from
// memory waits at every level for the store it made one level below. Here the node being
// updated is carried up in registers and only its sibling is read; the siblings are not written
// by the walk, so their loads can all be issued at once, and each level costs one 128-bit
// compare and two conditional moves. The three leaves of a collision share one walk above the
// point where their paths meet.
#include <bit>
#include <cstdint>
#include <limits>
#include <vector>

namespace knudsen::engine {

class EventTree {
 public:
  static constexpr double kNever = std::numeric_limits<double>::infinity();

  explicit EventTree(int slots = 1);

  int slots() const { return slots_; }
  double time(int slot) const { return time_of(key_[slot]); }
  double min_time() const { return time_of(root_key_); }
  int min_slot() const { return static_cast<int>(slot_[1]); }

  // Sets a leaf without restoring the tree; call settle() for the range afterwards.
  void set(int slot, double t) { key_[slot] = key_of(t); }
  // Restores the tree above the leaves lo..hi (inclusive).
  [[gnu::always_inline]] void settle(int lo, int hi) {
    if (hi > lo && hi - lo <= 2) {
      settle_near(lo, hi);
      return;
    }
    walk(leaves_ + lo);
    for (int j = (lo + 2) & ~1; j <= hi; j += 2) walk(leaves_ + j);
  }
  void update(int slot, double t) {
    set(slot, t);
    settle(slot, slot);
  }
  void rebuild();

 private:
  // A node holds the slot of the earliest event below it (a leaf, its own slot); that event's time
  // is its slot's key, so a walk stores one word a level. The root's key is kept beside it, so the
  // next event's time is one load. Nodes are ordered by (time, slot), so the root is the earliest
  // event with the lowest slot among equal times, whatever the order of updates, and a rebuilt
  // tree agrees with an updated one (checkpoints rely on it). The order does not depend on which
  // child is left, so a walk need not know it. Event times are never negative (the clock's origin
  // is moved forward, see Chain), and for non-negative doubles, +inf included, the order of the
  // bit patterns as unsigned integers is the order of the numbers.
  using Order = unsigned __int128;  // (key, slot): one compare orders two nodes
  using Node = std::uint64_t;       // 64 bits, so that an index needs no widening
  Order order_of(Node n) const {
    const std::uint64_t s = slot_[n];
    return (Order{key_[s]} << 64) | s;
  }
  static Order earlier(Order a, Order b) { return b < a ? b : a; }
  // Restores the nodes above node n, whose value is x, from the siblings along its path. (The
  // loop runs over the parent, so that the shift that gives it also ends the loop.)
  [[gnu::always_inline]] void walk(Node n, Order x) {
    for (Node p = n >> 1; p != 0; n = p, p >>= 1) {
      x = earlier(x, order_of(n ^ 1));
      slot_[p] = static_cast<std::uint32_t>(x);
    }
    root_key_ = static_cast<std::uint64_t>(x >> 64);
  }
  [[gnu::always_inline]] void walk(Node n) { walk(n, order_of(n)); }
  // The leaves of a collision (two or three adjacent ones): the walks from both ends go up side
  // by side until they meet, and one walk goes on from there. No sibling read lies on the other
  // walk (below the meeting point the walks are never siblings, and the middle leaf is a leaf),
  // so neither walk waits for the other's stores.
  [[gnu::always_inline]] void settle_near(int lo, int hi) {
    Node a = static_cast<Node>(leaves_ + lo), b = static_cast<Node>(leaves_ + hi);
    Order xa = order_of(a), xb = order_of(b);
    while ((a >> 1) != (b >> 1)) {
      xa = earlier(xa, order_of(a ^ 1));
      xb = earlier(xb, order_of(b ^ 1));
      a >>= 1;
      b >>= 1;
      slot_[a] = static_cast<std::uint32_t>(xa);
      slot_[b] = static_cast<std::uint32_t>(xb);
    }
    const Order x = earlier(xa, xb);
    slot_[a >> 1] = static_cast<std::uint32_t>(x);
    walk(a >> 1, x);
  }
  static std::uint64_t key_of(double t) { return std::bit_cast<std::uint64_t>(t); }
  static double time_of(std::uint64_t k) { return std::bit_cast<double>(k); }
  int slots_, leaves_;
  std::vector<std::uint64_t> key_;   // per slot (leaves_ of them, the padding never)
  std::vector<std::uint32_t> slot_;  // per node, 1..2 leaves_ - 1
  std::uint64_t root_key_;
};

}  // namespace knudsen::engine
