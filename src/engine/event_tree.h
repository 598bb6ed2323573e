#pragma once
// A tournament tree over a fixed set of event slots: each slot holds the time of its next event
// (+inf for none) and the root holds the earliest. In the chain there is exactly one candidate
// event per gap (N + 1 slots: hot wall, N - 1 neighbour pairs, right wall), and an event changes
// at most three adjacent slots, so updates are a set of leaves followed by a walk to the root.
//
// Why four children: the minimum of four times is two 128-bit loads and two SIMD minima, and the
// child that holds it is found by comparing the four with it, so a level costs about as much as
// a level of a binary tree and there are half as many. (A four-ary tree compared pairwise in
// scalar code cost twice a binary level and gained nothing.) The three leaves of a collision
// lie in one or two neighbouring groups of four and share one walk above the point where their
// paths meet.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace knudsen::engine {

class EventTree {
 public:
  static constexpr double kNever = std::numeric_limits<double>::infinity();

  explicit EventTree(int slots = 1);

  int slots() const { return slots_; }
  double time(int slot) const { return key_[leaves_ + slot]; }
  double min_time() const { return key_[1]; }
  int min_slot() const { return slot_[1]; }

  // Sets a leaf without restoring the tree; call settle() for the range afterwards.
  void set(int slot, double t) { key_[leaves_ + slot] = t; }
  // Restores the tree above the leaves lo..hi (inclusive). When they are at most four apart
  // (as in the chain), they lie in at most two neighbouring groups: the walks from both ends go
  // up side by side until they meet, and one walk goes on from there.
  [[gnu::always_inline]] void settle(int lo, int hi) {
    if (hi - lo > 4) {
      settle_range(lo, hi);
      return;
    }
    std::size_t a = (leaves_ + lo) >> 2, b = (leaves_ + hi) >> 2;
    for (; a != b; a >>= 2, b >>= 2) {
      summarize(a);
      summarize(b);
    }
    for (; a != 0; a >>= 2) summarize(a);
  }
  void update(int slot, double t) {
    set(slot, t);
    settle(slot, slot);
  }
  void rebuild() { settle_range(0, static_cast<int>(leaves_) - 1); }

 private:
  // A node is the earliest event below it: its time and the slot that holds it, in two arrays
  // so that a node's index addresses both. The root is node 1 and the children of node p are
  // 4p..4p+3, one aligned group, so level l holds nodes 4^l..2 4^l - 1 and the leaves (level D)
  // start at leaves_ = 4^D (the rest of the arrays is unused). Nodes are ordered by (time,
  // slot): a group's minimum goes to its first child with that time, and children are in slot
  // order, so the root is the earliest event with the lowest slot among equal times, whatever
  // the order of updates, and a rebuilt tree agrees with an updated one (checkpoints rely on it).
  // Times are never NaN or -0 (the clock's origin is moved forward, see Chain), so comparing
  // them as numbers orders them as the bit patterns did.
  //
  // Writes into node p the minimum of its four children.
  [[gnu::always_inline]] void summarize(std::size_t p) {
    const std::size_t c = 4 * p;
    const double* t = key_.data() + c;
#if defined(__SSE2__)
    const __m128d lo = _mm_load_pd(t), hi = _mm_load_pd(t + 2);
    __m128d m = _mm_min_pd(lo, hi);
    const __m128i swapped = _mm_shuffle_epi32(_mm_castpd_si128(m), 0x4e);
    m = _mm_min_pd(m, _mm_castsi128_pd(swapped));  // the minimum in both halves
    // The four compares packed into four 32-bit lanes, one sign bit each.
    const __m128i equal4 = _mm_packs_epi32(_mm_castpd_si128(_mm_cmpeq_pd(lo, m)),
                                           _mm_castpd_si128(_mm_cmpeq_pd(hi, m)));
    const unsigned equal = static_cast<unsigned>(_mm_movemask_ps(_mm_castsi128_ps(equal4)));
    key_[p] = _mm_cvtsd_f64(m);
#else
    double m = t[0];
    for (int i = 1; i < 4; ++i) m = t[i] < m ? t[i] : m;
    unsigned equal = 0;
    for (int i = 0; i < 4; ++i) equal |= static_cast<unsigned>(t[i] == m) << i;
    key_[p] = m;
#endif
    // (A NaN, only in a damaged checkpoint, which is then refused, matches nothing.)
    slot_[p] = slot_[c + __builtin_ctz(equal | 8u)];
  }
  void settle_range(int lo, int hi);
  int slots_;
  std::size_t leaves_;
  // 16-byte aligned (as operator new gives), so each group is two aligned loads.
  std::vector<double> key_;
  std::vector<std::int32_t> slot_;
};

}  // namespace knudsen::engine
