#include "runs/two_rods.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "common/error.h"
#include "engine/chain.h"

namespace knudsen::runs {
namespace {

// Samples both centres at the requested times; the engine flushes every rod before each stop.
struct Sampler {
  const std::vector<double>* times;
  std::size_t next = 0;
  Worldlines* out;
  double next_stop() const {
    return next < times->size() ? (*times)[next] : std::numeric_limits<double>::infinity();
  }
  template <class C>
  void stop(const C& chain) {
    out->t.push_back(chain.time());
    out->x1.push_back(chain.centre(0));
    out->x2.push_back(chain.centre(1));
    ++next;
  }
  void segment(int, double, double, double, double) {}
  void exchange(double, double) {}
};

}  // namespace

Worldlines two_rod_collision(const TwoRodSetup& s) {
  require(std::isfinite(s.e) && s.e > 0 && s.e <= 1, "e", "in (0, 1]", to_text(s.e));
  require(std::isfinite(s.v1) && std::abs(s.v1) <= 1e6, "v1", "a finite velocity, |v1| <= 1e6",
          to_text(s.v1));
  require(std::isfinite(s.v2) && std::abs(s.v2) <= 1e6, "v2", "a finite velocity, |v2| <= 1e6",
          to_text(s.v2));
  require(s.v2 < s.v1, "v2", "below v1 = " + to_text(s.v1) + " (the rods must approach)",
          to_text(s.v2));
  require(std::isfinite(s.d) && s.d > 0 && s.d <= 1e6, "d", "in (0, 1e6]", to_text(s.d));
  require(s.samples >= 8 && s.samples <= 1000000, "samples", "in [8, 1e6]",
          std::to_string(s.samples));

  // Contact at t_c in the middle of a tube with room to spare on both sides for [0, 2 t_c]:
  // after the contact no rod moves faster than max(|v1|, |v2|).
  const double tc = s.d / (s.v1 - s.v2);
  const double reach = 2 * tc * std::max(std::abs(s.v1), std::abs(s.v2)) + s.d;
  const double L = 4 * reach + 2 * s.d, mid = L / 2;
  engine::Chain chain({2, L, s.d, s.e, 1.0}, 1);
  chain.init_state({mid - 0.5 * s.d - s.v1 * tc, mid + 0.5 * s.d - s.v2 * tc}, {s.v1, s.v2});

  std::vector<double> times;
  for (int k = 0; k < s.samples; ++k) times.push_back(2 * tc * k / (s.samples - 1));
  Worldlines w;
  w.t_contact = tc;
  Sampler sampler{&times, 0, &w};
  chain.run_until(2 * tc, sampler);
  if (w.t.size() < times.size()) sampler.stop(chain);  // the last time is the end itself
  const auto& c = chain.counters();
  if (c.collisions != 1 || c.hot_wall_hits != 0 || c.right_wall_hits != 0)
    throw std::logic_error(
        "two-rod collision: the engine made " + std::to_string(c.collisions) + " collisions and " +
        std::to_string(c.hot_wall_hits + c.right_wall_hits) + " wall hits, not one collision");
  return w;
}

MeasuredCollision measure_collision(const Worldlines& w) {
  const std::size_t n = w.t.size();
  if (n < 4) throw UsageError("two-rod worldlines need at least 4 samples");
  auto slope = [&](const std::vector<double>& x, std::size_t a, std::size_t b) {
    return (x[b] - x[a]) / (w.t[b] - w.t[a]);
  };
  MeasuredCollision m;
  m.v1 = slope(w.x1, 0, 1);
  m.v2 = slope(w.x2, 0, 1);
  m.v1_after = slope(w.x1, n - 2, n - 1);
  m.v2_after = slope(w.x2, n - 2, n - 1);
  m.closest = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < n; ++k) m.closest = std::min(m.closest, w.x2[k] - w.x1[k]);
  return m;
}

nlohmann::json worldlines_to_json(const Worldlines& w) {
  return {{"worldlines", {{"t", w.t}, {"x1", w.x1}, {"x2", w.x2}}}, {"t_contact", w.t_contact}};
}

Worldlines worldlines_from_json(const nlohmann::json& j, const std::string& source) {
  try {
    Worldlines w;
    const auto& l = j.at("worldlines");
    w.t = l.at("t").get<std::vector<double>>();
    w.x1 = l.at("x1").get<std::vector<double>>();
    w.x2 = l.at("x2").get<std::vector<double>>();
    w.t_contact = j.at("t_contact").get<double>();
    if (w.x1.size() != w.t.size() || w.x2.size() != w.t.size())
      throw UsageError(source + ": worldlines of different lengths");
    return w;
  } catch (const nlohmann::json::exception& e) {
    throw UsageError(source + ": not a knudsen collision result (" + e.what() + ")");
  }
}

}  // namespace knudsen::runs
