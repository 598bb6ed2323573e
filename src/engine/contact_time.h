#pragma once
// When a gap closes: a gap of value g at time t, shrinking at -rate, closes at t + g / -rate if
// rate < 0 and never otherwise.
//
// Why without a branch: in the cluster whether a gap closes is nearly a coin toss (a quarter of
// a collision's new gaps open), so a branch on it is mispredicted often, and it lies on the
// event's critical path; the division it would skip costs less. A select of doubles compiles to
// a branch, so the choice is made on the bits. The time is the same to the bit either way.
#include <bit>
#include <cstdint>
#include <limits>

namespace knudsen::engine {

inline double contact_time(double g, double t, double rate) {
  const auto closes_at = std::bit_cast<std::uint64_t>(t + g / -rate);
  const auto never = std::bit_cast<std::uint64_t>(std::numeric_limits<double>::infinity());
  const std::uint64_t closes = -static_cast<std::uint64_t>(rate < 0);
  return std::bit_cast<double>((closes_at & closes) | (never & ~closes));
}

}  // namespace knudsen::engine
