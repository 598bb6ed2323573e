// knudsen hybrid: the localized-energy-exchange model of paper Sec. IV (Eqs. 16–17).
#include "commands/scene_specs.h"
#include "common/command.h"
#include "common/output.h"
#include "models/hybrid_model.h"

namespace knudsen::commands {
namespace {

int run_hybrid(int argc, char** argv) {
  const Params params = Params::parse("hybrid", scene_specs("hybrid"), argc, argv);
  const engine::System sys = check_continuum_scene(params);
  const double L = sys.L_over_d();
  const long long N = sys.N;
  require(static_cast<double>(N) <= L, "N", "<= L/d = " + to_text(L) + " (the cluster must fit)",
          std::to_string(N));
  const auto kind = models::parse_plateau(params.text("plateau"));
  const double T_plateau = models::plateau_temperature(kind, N, sys.e);
  require(T_plateau >= 0, "plateau", "wall or footnote when (N-1)(1-e) > 1 (leading gives T < 0)",
          params.text("plateau") + ", T = " + to_text(T_plateau));
  check_writable(params.text("out"), "--out");
  if (params.has("csv")) check_writable(params.text("csv"), "--csv");

  const auto h =
      models::hybrid_profile(N, L, T_plateau, static_cast<int>(params.integer("points")));
  nlohmann::json meta = provenance("hybrid", params, argc, argv);
  meta["x1"] = h.x1;
  meta["n_dilute"] = h.n_dilute;
  meta["T_plateau"] = h.T_plateau;
  meta["p"] = number_or_null(h.p);
  meta["L_over_d"] = L;
  nlohmann::json out = {{"meta", meta}, {"profile", {{"x", h.x}, {"n", h.n}, {"T", h.T}}}};
  if (params.has("csv"))
    write_file_atomically(params.text("csv"),
                          csv_table({"knudsen hybrid: x in d, n in 1/d, T in T0"}, {"x", "n", "T"},
                                    {&h.x, &h.n, &h.T}));
  write_file_atomically(params.text("out"), dump_json(out));
  return 0;
}

CommandRegistration reg{"hybrid", "localized-energy-exchange model (paper Sec. IV)", &run_hybrid};

}  // namespace
}  // namespace knudsen::commands
