#pragma once
// A tournament tree over a fixed set of event slots: each slot holds the time of its next event
// (+inf for none) and the root holds the earliest. In the chain there is exactly one candidate
// event per gap (N + 1 slots: hot wall, N - 1 neighbour pairs, right wall), and an event changes
// at most three adjacent slots, so updates are a set of leaves followed by one walk to the root.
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
  void settle(int lo, int hi);
  void update(int slot, double t) {
    set(slot, t);
    settle(slot, slot);
  }
  void rebuild();

 private:
  struct Node {
    std::uint64_t key;  // bit pattern of the event time
    std::uint64_t slot;
  };
  // The earlier of a left and a right node, the left one on a tie. Applied to the two children
  // of every node this makes the root the earliest event with the lowest slot among equal
  // times, whatever the order of updates, so a rebuilt tree agrees with an updated one.
  // Branch-free: which child wins is unpredictable, and a branch would mispredict half the time.
  // Event times are never negative (the clock's origin is moved forward, see Chain), and for
  // non-negative doubles, +inf included, the order of the bit patterns as unsigned integers is
  // the order of the numbers.
  static Node earlier(const Node& left, const Node& right) {
    const std::uint64_t take_right = -static_cast<std::uint64_t>(right.key < left.key);
    return {(left.key & ~take_right) | (right.key & take_right),
            (left.slot & ~take_right) | (right.slot & take_right)};
  }
  void recompute(int n) { node_[n] = earlier(node_[2 * n], node_[2 * n + 1]); }
  static std::uint64_t key_of(double t) { return std::bit_cast<std::uint64_t>(t); }
  static double time_of(std::uint64_t k) { return std::bit_cast<double>(k); }
  int slots_, leaves_;
  std::vector<Node> node_;
};

}  // namespace knudsen::engine
