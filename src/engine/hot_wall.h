#pragma once
// Random numbers and the hot wall. The generator is std::mt19937_64, whose output sequence the
// C++ standard fixes, and uniforms are made from its bits here (not by a library distribution),
// so a seed gives the same run with any standard library.
#include <cmath>
#include <cstdint>
#include <random>

namespace knudsen::engine {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : gen_(seed) {}
  // Uniform on (0, 1]: never 0, so log() below is finite.
  double uniform_open0() { return static_cast<double>((gen_() >> 11) + 1) * 0x1.0p-53; }
  // Uniform on [0, 1).
  double uniform() { return static_cast<double>(gen_() >> 11) * 0x1.0p-53; }
  std::mt19937_64& engine() { return gen_; }
  const std::mt19937_64& engine() const { return gen_; }

 private:
  std::mt19937_64 gen_;
};

// A speed from p(v) = (v / T0) exp(-v^2 / 2 T0), v > 0 (m = 1): the flux-weighted Maxwellian,
// sampled exactly by inverting its distribution function, v = sqrt(-2 T0 ln U).
inline double sample_hot_wall_speed(Rng& rng, double T0) {
  return std::sqrt(-2.0 * T0 * std::log(rng.uniform_open0()));
}

}  // namespace knudsen::engine
