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
  double time(int slot) const { return time_of(node_[leaves_ + slot].key); }
  double min_time() const { return time_of(node_[1].key); }
  int min_slot() const { return static_cast<int>(node_[1].slot); }

  // Sets a leaf without restoring the tree; call settle() for the range afterwards.
  void set(int slot, double t) { node_[leaves_ + slot].key = key_of(t); }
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
  // A node: the earliest event below it. Nodes are ordered by (time, slot), so the root is the
  // earliest event with the lowest slot among equal times, whatever the order of updates, and a
  // rebuilt tree agrees with an updated one (checkpoints rely on it). The order does not depend
  // on which child is left, so a walk need not know it. Event times are never negative (the
  // clock's origin is moved forward, see Chain), and for non-negative doubles, +inf included, the
  // order of the bit patterns as unsigned integers is the order of the numbers.
  struct Node {
    std::uint64_t slot;
    std::uint64_t key;  // bit pattern of the event time
  };
  using Order = unsigned __int128;  // (key, slot): one compare orders two nodes
  static Order order_of(const Node& n) { return (Order{n.key} << 64) | n.slot; }
  static Node node_of(Order o) {
    return {static_cast<std::uint64_t>(o), static_cast<std::uint64_t>(o >> 64)};
  }
  static Order earlier(Order a, Order b) { return b < a ? b : a; }
  // Restores the nodes above node n, whose value is x, from the siblings along its path.
  void walk(unsigned n, Order x) {
    Node* const node = node_.data();
    for (; n > 1; n >>= 1) {
      x = earlier(x, order_of(node[n ^ 1]));
      node[n >> 1] = node_of(x);
    }
  }
  void walk(unsigned n) { walk(n, order_of(node_[n])); }
  // The leaves of a collision (two or three adjacent ones): the walks from both ends go up side
  // by side until they meet, and one walk goes on from there. No sibling read lies on the other
  // walk (below the meeting point the walks are never siblings, and the middle leaf is a leaf),
  // so neither walk waits for the other's stores.
  void settle_near(int lo, int hi) {
    Node* const node = node_.data();
    unsigned a = leaves_ + lo, b = leaves_ + hi;
    Order xa = order_of(node[a]), xb = order_of(node[b]);
    while ((a >> 1) != (b >> 1)) {
      xa = earlier(xa, order_of(node[a ^ 1]));
      xb = earlier(xb, order_of(node[b ^ 1]));
      a >>= 1;
      b >>= 1;
      node[a] = node_of(xa);
      node[b] = node_of(xb);
    }
    const Order x = earlier(xa, xb);
    node[a >> 1] = node_of(x);
    walk(a >> 1, x);
  }
  static std::uint64_t key_of(double t) { return std::bit_cast<std::uint64_t>(t); }
  static double time_of(std::uint64_t k) { return std::bit_cast<double>(k); }
  int slots_, leaves_;
  std::vector<Node> node_;
};

}  // namespace knudsen::engine
