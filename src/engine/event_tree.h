#pragma once
// A tournament tree over a fixed set of event slots: each slot holds the time of its next event
// (+inf for none) and the root holds the earliest. In the chain there is exactly one candidate
// event per gap (N + 1 slots: hot wall, N - 1 neighbour pairs, right wall), and an event changes
// at most three adjacent slots, so updates are a set of leaves followed by a walk to the root.
//
// The slots are cut into blocks of kBlock = 8 (one cache line of times). A block's earliest slot
// is found by a scan of its eight times; the blocks are the leaves of a binary tree above them.
// An event's three slots lie in one block three times in four, so it costs one scan and one
// walk of log2(N / 8) levels, where a binary tree over the slots would walk three more levels
// (with two walks side by side below the point where the slots' paths meet).
//
// Why the scan and the walk are written as they are: the next event cannot start before the root
// is known, so their latency, not only their work, is the cost.
// - The scan reads the eight times with 8-byte loads, the width of the stores set() has just
//   made: a wider load over a narrower store that has not yet reached the cache is not
//   forwarded, and waits until it has (SIMD scans were slower for that reason). Its minimum is
//   taken by a tree of compares and conditional moves, three deep.
// - A walk that re-reads both children of each node waits at every level for the store it made
//   one level below. Here the node being updated is carried up in registers and only its
//   sibling is read; the siblings are not written by the walk, so their loads can all be issued
//   at once, and each level costs one 128-bit compare and two conditional moves.
#include <emmintrin.h>

#include <bit>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <new>
#include <vector>

namespace knudsen::engine {

class EventTree {
 public:
  static constexpr double kNever = std::numeric_limits<double>::infinity();
  static constexpr int kBlock = 8;

  explicit EventTree(int slots = 1);

  int slots() const { return slots_; }
  double time(int slot) const { return time_[slot]; }
  double min_time() const { return time_of(key_[1]); }
  int min_slot() const {
    const auto b = static_cast<unsigned>(slot_[1]);
    return static_cast<int>(b * kBlock + first_[b]);
  }

  // Sets a slot without restoring the tree; call settle() for the range afterwards.
  void set(int slot, double t) { time_[slot] = t; }
  // Restores the tree above the slots lo..hi (inclusive).
  [[gnu::always_inline]] void settle(int lo, int hi) {
    const unsigned b = static_cast<unsigned>(lo) / kBlock, c = static_cast<unsigned>(hi) / kBlock;
    if (b == c) {
      settle_block(b);
    } else if (c == b + 1) {
      // The range crosses into a block by one slot only (a quarter of the events): that block is
      // unchanged unless the slot held its earliest time or is now earlier.
      if (lo % kBlock == kBlock - 1 && unchanged(lo)) {
        if (!(hi % kBlock == 0 && unchanged(hi))) settle_block(c);
      } else if (hi % kBlock == 0 && unchanged(hi)) {
        settle_block(b);
      } else {
        settle_pair(b, scan(b), scan(c));
      }
    } else {
      settle_blocks(b, c);
    }
  }
  void update(int slot, double t) {
    set(slot, t);
    settle(slot, slot);
  }
  void rebuild();

 private:
  // A node is the earliest event below it: its time (as the bit pattern key_) and its block, kept
  // in two arrays so that a node's index addresses both directly. Nodes are ordered by (time,
  // block), and a block's earliest slot is its first with that time, so the root is the earliest
  // event with the lowest slot among equal times, whatever the order of updates, and a rebuilt
  // tree agrees with an updated one (checkpoints rely on it).
  // The order does not depend on which child is left, so a walk need not know it. Event times
  // are never negative (the clock's origin is moved forward, see Chain), and for non-negative
  // doubles, +inf included, the order of the bit patterns as unsigned integers is the order of
  // the numbers.
  using Order = unsigned __int128;  // (key, slot): one compare orders two nodes
  static Order order(std::uint64_t key, std::uint64_t slot) { return (Order{key} << 64) | slot; }
  Order order_of(unsigned n) const { return order(key_[n], slot_[n]); }
  void store(unsigned n, Order o) {
    key_[n] = static_cast<std::uint64_t>(o >> 64);
    slot_[n] = static_cast<std::uint64_t>(o);
  }
  static Order earlier(Order a, Order b) { return b < a ? b : a; }

  // Two times by two 8-byte loads, kept apart: merged into one 16-byte load they would not be
  // forwarded from set()'s stores.
  [[gnu::always_inline]] static __m128d pair(const double* t) {
    __m128d v = _mm_load_sd(t);
    asm("" : "+x"(v));
    return _mm_loadh_pd(v, t + 1);
  }
  // Block b's earliest time, as the tree's leaf for the block: (key, b). The slot that holds it,
  // the first of the block's slots with that time, goes to first_[b]; the walk above does not
  // wait for it.
  [[gnu::always_inline]] Order scan(unsigned b) {
    const double* t = time_.data() + b * kBlock;
    const __m128d v0 = pair(t), v1 = pair(t + 2), v2 = pair(t + 4), v3 = pair(t + 6);
    // Times are never NaN or -0, so MINPD orders them as the keys do.
    __m128d m = _mm_min_pd(_mm_min_pd(v0, v1), _mm_min_pd(v2, v3));
    m = _mm_min_sd(m, _mm_unpackhi_pd(m, m));
    const __m128d mm = _mm_unpacklo_pd(m, m);
    const __m128i e01 = _mm_packs_epi32(_mm_castpd_si128(_mm_cmpeq_pd(v0, mm)),
                                        _mm_castpd_si128(_mm_cmpeq_pd(v1, mm)));
    const __m128i e23 = _mm_packs_epi32(_mm_castpd_si128(_mm_cmpeq_pd(v2, mm)),
                                        _mm_castpd_si128(_mm_cmpeq_pd(v3, mm)));
    // Two mask bits a slot; the top bit only makes the count defined (m is one of the times).
    const unsigned hits = static_cast<unsigned>(_mm_movemask_epi8(_mm_packs_epi16(e01, e23)));
    first_[b] = static_cast<std::uint8_t>(__builtin_ctz(hits | 0x8000u) / 2);
    return order(key_of(_mm_cvtsd_f64(m)), b);
  }
  // Restores the nodes above node n, whose value is x, from the siblings along its path.
  [[gnu::always_inline]] void walk(unsigned n, Order x) {
    for (; n > 1; n >>= 1) {
      x = earlier(x, order_of(n ^ 1));
      store(n >> 1, x);
    }
  }
  void walk(unsigned n) { walk(n, order_of(n)); }
  [[gnu::always_inline]] void settle_block(unsigned b) {
    const unsigned n = top_ + b;
    const Order x = scan(b);
    store(n, x);
    walk(n, x);
  }
  // Whether the block of `slot`, in which only that slot was set, keeps its earliest time and
  // its first slot with it: the slot did not hold it and is now later.
  bool unchanged(int slot) const {
    const unsigned b = static_cast<unsigned>(slot) / kBlock;
    return first_[b] != static_cast<unsigned>(slot) % kBlock && key_of(time_[slot]) > key_[top_ + b];
  }
  // Blocks b..c, more than two (not in the event loop).
  [[gnu::noinline]] void settle_blocks(unsigned b, unsigned c);
  // Two neighbouring blocks b and b + 1 with new values xa and xb: the walks from both go up side
  // by side until they meet, and one walk goes on from there. No sibling read lies on the other
  // walk (below the meeting point the walks are never siblings), so neither waits for the
  // other's stores.
  [[gnu::always_inline]] void settle_pair(unsigned b, Order xa, Order xb) {
    unsigned a = top_ + b, c = a + 1;
    store(a, xa);
    store(c, xb);
    while ((a >> 1) != (c >> 1)) {
      xa = earlier(xa, order_of(a ^ 1));
      xb = earlier(xb, order_of(c ^ 1));
      a >>= 1;
      c >>= 1;
      store(a, xa);
      store(c, xb);
    }
    const Order x = earlier(xa, xb);
    store(a >> 1, x);
    walk(a >> 1, x);
  }
  static std::uint64_t key_of(double t) { return std::bit_cast<std::uint64_t>(t); }
  static double time_of(std::uint64_t k) { return std::bit_cast<double>(k); }

  // The slots' times in blocks of one cache line each; slots beyond the last hold +inf.
  template <class T>
  struct CacheLines {
    using value_type = T;
    CacheLines() = default;
    template <class U>
    CacheLines(const CacheLines<U>&) {}
    T* allocate(std::size_t n) {
      return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t{64}));
    }
    void deallocate(T* p, std::size_t) { ::operator delete(p, std::align_val_t{64}); }
    friend bool operator==(const CacheLines&, const CacheLines&) { return true; }
  };
  std::vector<double, CacheLines<double>> time_;
  int slots_;
  unsigned top_;  // top_: the first leaf of the tree above the blocks (a power of two)
  std::vector<std::uint8_t> first_;          // per block: its earliest slot - 8 b
  std::vector<std::uint64_t> key_, slot_;  // the tree above the blocks; slot_: a block
};

}  // namespace knudsen::engine
