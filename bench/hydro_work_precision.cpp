// Work against precision of the continuum solvers: the max-norm error of the shooting solution
// (T̃ and ñ) against the closed form, and its CPU time, over a range of integrator tolerances;
// and the cost of the closed form itself. Prints a table; `--out FILE.json` also writes it.
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "models/exact_solution.h"
#include "models/profile_sampling.h"
#include "models/shooting_solver.h"

using namespace knudsen::models;

namespace {

double cpu_now() {
  return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

}  // namespace

int main(int argc, char** argv) {
  std::string out;
  for (int i = 1; i + 1 < argc; ++i)
    if (std::string(argv[i]) == "--out") out = argv[i + 1];

  // The paper's Fig. 5 scene with a C for which the problem is well conditioned (T̃_L ≈ 3e-5).
  HydroProblem pb;
  pb.N = 187;
  pb.L = 1000;
  pb.epsilon = epsilon_of(0.9999);
  pb.C = 10;
  const int points = 400;

  // Closed form: construction plus a full sampled profile, repeated for a measurable time.
  const double t0 = cpu_now();
  int reps = 0;
  std::vector<ProfilePoint> ref;
  do {
    const ExactSolution sol(pb);
    ref = sample_profile([&](double x) { return sol.at_position(x); }, pb.L, points);
    ++reps;
  } while (cpu_now() - t0 < 0.2);
  const double exact_seconds = (cpu_now() - t0) / reps;
  const ExactSolution exact(pb);

  nlohmann::json rows = nlohmann::json::array();
  std::printf("N=%lld L=%g e=0.9999 C=%g; closed form + %d-point profile: %.3g s\n", pb.N, pb.L,
              pb.C, points, exact_seconds);
  std::printf("%10s %12s %12s %12s %10s %12s\n", "rtol", "err_T", "err_n", "cpu_s", "steps",
              "f_evals");
  for (double rtol = 1e-4; rtol >= 1e-14 * 0.999; rtol /= 10) {
    const ShootingSolution shot(pb, ShootingOptions{rtol});
    double eT = 0, en = 0;
    for (const auto& r : ref) {
      const auto s = shot.at_position(r.x);
      eT = std::max(eT, std::fabs(s.T - r.T));
      en = std::max(en, std::fabs(s.n - r.n));
    }
    const auto& w = shot.work();
    std::printf("%10.0e %12.3e %12.3e %12.4f %10lld %12lld\n", rtol, eT, en, w.cpu_seconds, w.steps,
                w.function_evaluations);
    rows.push_back({{"rtol", rtol},
                    {"error_T", eT},
                    {"error_n", en},
                    {"cpu_seconds", w.cpu_seconds},
                    {"steps", w.steps},
                    {"function_evaluations", w.function_evaluations}});
  }
  if (!out.empty()) {
    nlohmann::json j = {{"problem", {{"N", pb.N}, {"L_over_d", pb.L}, {"e", 0.9999}, {"C", pb.C}}},
                        {"exact", {{"cpu_seconds", exact_seconds}, {"points", points}}},
                        {"shooting", rows}};
    std::ofstream(out) << j.dump(1) << "\n";
  }
  return 0;
}
