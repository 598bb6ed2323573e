#pragma once
// A candidate for the engine's event queue, measured against its tournament tree by the floor
// benchmark (bench/md_engine.cpp) and not adopted. It beat the tree's first form with AVX-512
// only (NATIVE=1); since the tree's walks carry the updated node in registers it is slower in
// both builds (floor at N = 187: 42-60 against 31-35 ns portable, 49 against 39 ns with
// -march=native). Kept so that the comparison can be rerun.
//
// A fixed set of event slots, each holding the time of its next event
// (+inf for none), and the earliest of them, the lowest slot among equal times. In the chain
// there is one slot per gap (N + 1: hot wall, N - 1 neighbour pairs, right wall), and an event
// changes at most three adjacent slots: they are set, then settle() restores the minimum.
//
// Why blocks and not a binary tree: a tournament tree walks log2(N) dependent levels per event,
// each a load, a compare and a store . Here the slots are cut into blocks of kBlock consecutive
// times; each block's minimum (and its first slot) is kept one level up, and so on until one block
// is left. A block's minimum is found by a SIMD scan of its kBlock times, so an event costs one
// scan per level, and there are only two levels up to 256 slots and three up to 4096.
//
// Ties: a block's minimum goes to its first slot holding that time, and the blocks of a level are
// scanned in order, so the result is the lowest slot among equal times whatever the order of
// updates (a rebuilt queue agrees with an updated one; checkpoints rely on it). Times are never
// NaN; +inf is a time like any other.
#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

namespace knudsen::bench {

class BlockQueue {
 public:
  static constexpr double kNever = std::numeric_limits<double>::infinity();
  static constexpr int kBlock = 16;

  explicit BlockQueue(int slots = 1);

  int slots() const { return slots_; }
  double time(int slot) const { return level_[0].time[slot]; }
  double min_time() const { return min_time_; }
  int min_slot() const { return min_slot_; }

  // Sets a slot without restoring the minimum; call settle() for the range afterwards.
  void set(int slot, double t) { level_[0].time[slot] = t; }
  // Restores the minimum after the slots lo..hi (inclusive) were set.
  void settle(int lo, int hi) {
    for (std::size_t l = 0; l + 1 < level_.size(); ++l) {
      lo /= kBlock;
      hi /= kBlock;
      for (int b = lo; b <= hi; ++b) summarize(l, b);
    }
    min_slot_ =
        slot_of(level_.size() - 1, first_min(level_.back().time.data(), kBlock, kBlock, min_time_));
  }
  void update(int slot, double t) {
    set(slot, t);
    settle(slot, slot);
  }
  void rebuild();

  // The fast path of an event, in two halves around the set() calls of slots lo..hi (at most
  // three adjacent slots): exclude() takes, at every level, the minimum of the blocks involved
  // without the entries about to change; it reads nothing that is about to be written, so it runs
  // while the new times are still being computed. settle(excluded) then only compares those
  // minima with the new entries, level by level.
  static constexpr int kMaxLevels = 8;
  struct Excluded {
    int lo, hi;
    double time[kMaxLevels][2];
    std::int32_t slot[kMaxLevels][2];
  };
  Excluded exclude(int lo, int hi) const {
    Excluded x;
    x.lo = lo;
    x.hi = hi;
    for (std::size_t l = 0; l < level_.size(); ++l) {
      const int b0 = lo / kBlock, b1 = hi / kBlock;
      for (int c = b0; c <= b1; ++c) {
        const int j = c * kBlock + first_min(level_[l].time.data() + c * kBlock, lo - c * kBlock,
                                             hi - c * kBlock, x.time[l][c - b0]);
        x.slot[l][c - b0] = slot_of(l, j);
      }
      lo = b0;
      hi = b1;
    }
    return x;
  }
  void settle(const Excluded& x) {
    int lo = x.lo, hi = x.hi;
    for (std::size_t l = 0; l < level_.size(); ++l) {
      const int b0 = lo / kBlock, b1 = hi / kBlock;
      const Level& in = level_[l];
      for (int c = b0; c <= b1; ++c) {
        double t = x.time[l][c - b0];
        std::int32_t s = x.slot[l][c - b0];
        const int j1 = std::min(hi, c * kBlock + kBlock - 1);
        for (int j = std::max(lo, c * kBlock); j <= j1; ++j) {
          const double tj = in.time[j];
          const std::int32_t sj = slot_of(l, j);
          const bool take = tj < t || (tj == t && sj < s);
          t = take ? tj : t;
          s = take ? sj : s;
        }
        if (l + 1 < level_.size()) {
          level_[l + 1].time[c] = t;
          level_[l + 1].slot[c] = s;
        } else {
          min_time_ = t;
          min_slot_ = s;
        }
      }
      lo = b0;
      hi = b1;
    }
  }

 private:
  // One level: times in blocks of kBlock (padded with kNever); above the slots, each entry is a
  // block's minimum one level down, with the slot it came from.
  struct Level {
    std::vector<double> time;
    std::vector<std::int32_t> slot;
  };
  std::int32_t slot_of(std::size_t l, int j) const { return l == 0 ? j : level_[l].slot[j]; }
  // Writes block b of level l's minimum into level l + 1.
  void summarize(std::size_t l, int b) {
    double m;
    const int j = b * kBlock + first_min(level_[l].time.data() + b * kBlock, kBlock, kBlock, m);
    level_[l + 1].time[b] = m;
    level_[l + 1].slot[b] = slot_of(l, j);
  }
  // The minimum m of the kBlock times at t, the entries lo..hi left out (none when lo > hi or
  // outside the block), and the index of its first occurrence.
  static int first_min(const double* t, int lo, int hi, double& m);

  int slots_;
  std::vector<Level> level_;
  double min_time_ = kNever;
  int min_slot_ = 0;
};

inline int BlockQueue::first_min(const double* t, int lo, int hi, double& m) {
  static_assert(kBlock == 16, "the scans below are written for blocks of 16");
  const double inf = kNever;
#if defined(__AVX512F__)
  const unsigned out =
      hi < lo ? 0u : (((2u << std::min(hi, 15)) - 1) & ~((1u << std::max(lo, 0)) - 1));
  const __m512d vinf = _mm512_set1_pd(inf);
  const __m512d a = _mm512_mask_mov_pd(_mm512_loadu_pd(t), out & 0xff, vinf);
  const __m512d b = _mm512_mask_mov_pd(_mm512_loadu_pd(t + 8), out >> 8, vinf);
  m = _mm512_reduce_min_pd(_mm512_min_pd(a, b));
  const __m512d mm = _mm512_set1_pd(m);
  const unsigned mask = _mm512_cmpeq_pd_mask(a, mm) | (_mm512_cmpeq_pd_mask(b, mm) << 8);
#elif defined(__SSE2__)
  const __m128d vlo = _mm_set1_pd(lo), vhi = _mm_set1_pd(hi), vinf = _mm_set1_pd(inf);
  __m128d x[8];
  for (int i = 0; i < 8; ++i) {
    const __m128d idx = _mm_set_pd(2 * i + 1, 2 * i);
    const __m128d out = _mm_and_pd(_mm_cmple_pd(vlo, idx), _mm_cmple_pd(idx, vhi));
    x[i] = _mm_or_pd(_mm_and_pd(out, vinf), _mm_andnot_pd(out, _mm_loadu_pd(t + 2 * i)));
  }
  __m128d v = _mm_min_pd(_mm_min_pd(_mm_min_pd(x[0], x[1]), _mm_min_pd(x[2], x[3])),
                         _mm_min_pd(_mm_min_pd(x[4], x[5]), _mm_min_pd(x[6], x[7])));
  v = _mm_min_pd(v, _mm_unpackhi_pd(v, v));
  v = _mm_unpacklo_pd(v, v);
  m = _mm_cvtsd_f64(v);
  unsigned mask = 0;
  for (int i = 0; i < 8; ++i)
    mask |= static_cast<unsigned>(_mm_movemask_pd(_mm_cmpeq_pd(x[i], v))) << (2 * i);
#else
  double x[kBlock];
  for (int i = 0; i < kBlock; ++i) x[i] = i >= lo && i <= hi ? inf : t[i];
  m = x[0];
  for (int i = 1; i < kBlock; ++i) m = x[i] < m ? x[i] : m;
  unsigned mask = 0;
  for (int i = 0; i < kBlock; ++i) mask |= static_cast<unsigned>(x[i] == m) << i;
#endif
  // A NaN time (only in a damaged checkpoint, which is then refused) matches nothing.
  return __builtin_ctz(mask | (1u << (kBlock - 1)));
}

inline BlockQueue::BlockQueue(int slots) : slots_(slots) {
  // Level sizes: the slots, then one entry per block below, until one block holds them all.
  int n = slots;
  for (;;) {
    const int blocks = (n + kBlock - 1) / kBlock;
    Level l;
    l.time.assign(static_cast<std::size_t>(blocks) * kBlock, kNever);
    if (!level_.empty()) l.slot.assign(l.time.size(), 0);
    level_.push_back(std::move(l));
    if (blocks == 1) break;
    n = blocks;
  }
  rebuild();
}

inline void BlockQueue::rebuild() {
  settle(0, slots_ - 1);
}

}  // namespace knudsen::bench
