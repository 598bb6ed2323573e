#pragma once
// A plain tournament tree for the floor benchmark (bench/md_engine.cpp), beside the engine's
// (src/engine/event_tree.h), so that what the engine's walk buys can be measured: settle()
// recomputes every node above the changed leaves from both of its children, read back from
// memory, level by level. Same interface, same order of events (earliest time, lowest slot on
// ties).
#include <bit>
#include <cstdint>
#include <limits>
#include <vector>

namespace knudsen::bench {

class PlainTree {
 public:
  static constexpr double kNever = std::numeric_limits<double>::infinity();

  explicit PlainTree(int slots = 1) : leaves_(1) {
    while (leaves_ < slots) leaves_ *= 2;
    node_.assign(2 * leaves_, Node{key_of(kNever), 0});
    for (int k = 0; k < leaves_; ++k) node_[leaves_ + k].slot = k;
    rebuild();
  }

  double min_time() const { return std::bit_cast<double>(node_[1].key); }
  int min_slot() const { return static_cast<int>(node_[1].slot); }
  void set(int slot, double t) { node_[leaves_ + slot].key = key_of(t); }
  void settle(int lo, int hi) {
    for (int a = (leaves_ + lo) >> 1, b = (leaves_ + hi) >> 1; a >= 1; a >>= 1, b >>= 1)
      for (int n = a; n <= b; ++n) recompute(n);
  }
  void rebuild() {
    for (int n = leaves_ - 1; n >= 1; --n) recompute(n);
  }

 private:
  struct Node {
    std::uint64_t key;  // bit pattern of the (non-negative) event time
    std::uint64_t slot;
  };
  // The left child on a tie; branch-free.
  void recompute(int n) {
    const Node& l = node_[2 * n];
    const Node& r = node_[2 * n + 1];
    const std::uint64_t take_right = -static_cast<std::uint64_t>(r.key < l.key);
    node_[n] = {(l.key & ~take_right) | (r.key & take_right),
                (l.slot & ~take_right) | (r.slot & take_right)};
  }
  static std::uint64_t key_of(double t) { return std::bit_cast<std::uint64_t>(t); }
  int leaves_;
  std::vector<Node> node_;
};

}  // namespace knudsen::bench
