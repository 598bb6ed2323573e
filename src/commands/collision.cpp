// knudsen collision: the worldlines of two rods through one collision, run by the engine (the
// paper's Fig. 2), with the velocities before and after read off them.
#include "common/command.h"
#include "common/error.h"
#include "common/output.h"
#include "common/params.h"
#include "runs/two_rods.h"

namespace knudsen {
namespace {

int run_collision_command(const Params& p, int argc, char** argv) {
  runs::TwoRodSetup s;
  s.e = p.real("e");
  s.v1 = p.real("v1");
  s.v2 = p.real("v2");
  s.d = p.real("d");
  require(p.integer("samples") >= 8 && p.integer("samples") <= 1000000, "samples", "in [8, 1e6]",
          std::to_string(p.integer("samples")));
  s.samples = static_cast<int>(p.integer("samples"));
  check_writable(p.text("out"), "--out");
  if (p.has("csv")) check_writable(p.text("csv"), "--csv");

  const runs::Worldlines w = runs::two_rod_collision(s);
  const runs::MeasuredCollision m = runs::measure_collision(w);
  nlohmann::json j = runs::worldlines_to_json(w);
  auto& meta = j["meta"] = provenance("collision", p, argc, argv);
  // What the worldlines show, for the report; `knudsen check` measures them again itself.
  meta["measured"] = {{"v1", m.v1},
                      {"v2", m.v2},
                      {"v1_after", m.v1_after},
                      {"v2_after", m.v2_after},
                      {"momentum_before", m.v1 + m.v2},
                      {"momentum_after", m.v1_after + m.v2_after},
                      {"restitution", -(m.v2_after - m.v1_after) / (m.v2 - m.v1)},
                      {"closest_approach", m.closest}};
  if (p.has("csv")) {
    std::vector<double> x1_lo, x1_hi, x2_lo, x2_hi;
    for (std::size_t k = 0; k < w.t.size(); ++k) {
      x1_lo.push_back(w.x1[k] - 0.5 * s.d);
      x1_hi.push_back(w.x1[k] + 0.5 * s.d);
      x2_lo.push_back(w.x2[k] - 0.5 * s.d);
      x2_hi.push_back(w.x2[k] + 0.5 * s.d);
    }
    write_file_atomically(p.text("csv"),
                          csv_table({std::string("knudsen collision ") + version(),
                                     "params " + meta["params"].dump()},
                                    {"t", "x1", "x2", "x1_lo", "x1_hi", "x2_lo", "x2_hi"},
                                    {&w.t, &w.x1, &w.x2, &x1_lo, &x1_hi, &x2_lo, &x2_hi}));
  }
  write_file_atomically(p.text("out"), dump_json(j));
  return 0;
}

using K = ParamKind;
const CommandRegistration reg{
    "collision",
    "two rods through one collision by the engine's rule (Fig. 2)",
    {{"e", K::Real, nullptr, "coefficient of restitution, 0 < e <= 1"},
     {"v1", K::Real, nullptr, "velocity of the left rod before the collision, in sqrt(T0/m)"},
     {"v2", K::Real, nullptr, "velocity of the right rod before the collision (below v1)"},
     {"d", K::Real, 1.0, "rod diameter"},
     {"samples", K::Integer, 401, "sample times of the worldlines, the contact in the middle"},
     {"out", K::Text, nullptr, "output JSON file", {}, false, false},
     {"csv", K::Text, nullptr, "also write the worldlines as CSV", {}, true, false}},
    &run_collision_command};

}  // namespace
}  // namespace knudsen
