// knudsen hybrid: the localized-energy-exchange model of paper Sec. IV (Eqs. 16–17).
#include "commands/continuum_scene.h"
#include "common/command.h"
#include "common/output.h"
#include "common/scene_keys.h"
#include "models/hybrid_model.h"

namespace knudsen::commands {
namespace {

int run_hybrid(int argc, char** argv) {
  auto specs = continuum_scene_specs();
  specs.push_back({"plateau",
                   ParamKind::Choice,
                   "wall",
                   "temperature of the commuting particle: wall (T0, Eq. 16), footnote "
                   "([1-(1-e)/2]^{2(N-1)} T0) or leading ([1-(N-1)(1-e)] T0)",
                   {"wall", "footnote", "leading"}});
  const Params params = Params::parse("hybrid", with_foreign_scene_keys(specs), argc, argv);
  check_continuum_scene(params);
  const double L = params.real("L") / params.real("d");
  const long long N = params.integer("N");
  require(static_cast<double>(N) <= L, "N", "<= L/d = " + to_text(L) + " (the cluster must fit)",
          std::to_string(N));
  const auto kind = models::parse_plateau(params.text("plateau"));
  const double T_plateau = models::plateau_temperature(kind, N, params.real("e"));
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
