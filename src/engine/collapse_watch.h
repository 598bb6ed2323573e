#pragma once
// The inelastic-collapse watchdog. Where N(1 - e^2) is well above 1, a group of rods can collide
// infinitely often in a finite time (McNamara & Young, Phys. Fluids A 4, 496 (1992)): the event
// loop then performs collisions at full speed while the simulated time converges, and in
// floating point it stalls for good or crawls by round-off. Nothing the run produces after that
// point means anything, so the watchdog stops it with a message naming N(1 - e^2) and the
// remedies.
//
// The test, applied every kEvery collisions: a stall is `limit` collisions while the simulated
// time advanced by less than kSpan t0. How the numbers were chosen (measured with this engine):
//   - legitimate dynamics is far from it: the densest steady state of the paper (N = 567,
//     e = 0.9999) makes ~6e3 collisions per t0, so 2^24 collisions span ~3e3 t0, 1e9 times kSpan;
//   - a collapse is deep inside it: N = 187, e = 0.9 from a homogeneous start crawls by 1e-9 to
//     1e-8 t0 per 2^24 collisions, from a cluster start it stops completely;
//   - but an impact on a close-packed cluster (all gaps exactly zero, the cluster start) is a
//     legitimate stall: it is resolved by a cascade of collisions at one instant, which for
//     N = 990, e = 0.9999 (N(1 - e^2) = 0.2) takes 1.4e8 collisions. Collapse needs
//     N(1 - e^2) of order 1 or more, so below 1 the limit is raised to 2^32 (minutes at the
//     engine's speed), which keeps only the guarantee that the run cannot hang.
// With N(1 - e^2) > 1 the limit 2^24 stops a collapsing run within ~2-3 s.
#include <cstdint>
#include <string>

#include "common/error.h"
#include "engine/system.h"

namespace knudsen::engine {

// A UsageError: the parameters, not the program, are at fault (exit status 2).
struct InelasticCollapse : UsageError {
  using UsageError::UsageError;
};

class CollapseWatch {
 public:
  static constexpr std::uint64_t kEvery = std::uint64_t{1} << 20;  // collisions between checks
  static constexpr double kSpan = 1e-6;                            // in t0

  CollapseWatch() = default;
  explicit CollapseWatch(const System& sys);

  std::uint64_t limit() const { return limit_; }
  // Called with the total time and the collision count; throws InelasticCollapse on a stall.
  void check(double time, std::uint64_t collisions) {
    if (time - mark_time_ >= span_) {
      mark_time_ = time;
      mark_collisions_ = collisions;
    } else if (collisions - mark_collisions_ >= limit_) {
      fail(time);
    }
  }

  // The state, for checkpoints.
  double mark_time() const { return mark_time_; }
  std::uint64_t mark_collisions() const { return mark_collisions_; }
  void restore(double mark_time, std::uint64_t mark_collisions) {
    mark_time_ = mark_time;
    mark_collisions_ = mark_collisions;
  }

 private:
  [[noreturn]] void fail(double time) const;

  System sys_;
  double span_ = 0;
  std::uint64_t limit_ = ~std::uint64_t{0};
  double mark_time_ = 0;
  std::uint64_t mark_collisions_ = 0;
};

}  // namespace knudsen::engine
