#pragma once
// A tournament tree over a fixed set of event slots: each slot holds the time of its next event
// (+inf for none) and the root holds the earliest. In the chain there is exactly one candidate
// event per gap (N + 1 slots: hot wall, N - 1 neighbour pairs, right wall), and an event changes
// at most three adjacent slots, so updates are a set of leaves followed by one walk to the root.
#include <cstdint>
#include <limits>
#include <vector>

namespace knudsen::engine {

class EventTree {
 public:
  static constexpr double kNever = std::numeric_limits<double>::infinity();

  explicit EventTree(int slots = 1);

  int slots() const { return slots_; }
  double time(int slot) const { return node_[leaves_ + slot].t; }
  double min_time() const { return node_[1].t; }
  int min_slot() const { return node_[1].slot; }

  // Sets a leaf without restoring the tree; call settle() for the range afterwards.
  void set(int slot, double t) { node_[leaves_ + slot].t = t; }
  // Restores the tree above the leaves lo..hi (inclusive).
  void settle(int lo, int hi);
  void update(int slot, double t) {
    set(slot, t);
    settle(slot, slot);
  }
  void rebuild();

 private:
  struct Node {
    double t;
    std::int32_t slot;
  };
  void recompute(int n) {
    const Node& a = node_[2 * n];
    const Node& b = node_[2 * n + 1];
    node_[n] = (b.t < a.t) ? b : a;
  }
  int slots_, leaves_;
  std::vector<Node> node_;
};

}  // namespace knudsen::engine
