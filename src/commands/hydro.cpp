// knudsen hydro: the steady state of the hydrodynamic model (paper Sec. III), by the closed form
// or by the paper's shooting method, for the paper's vdw closure or Du–Li–Kadanoff's ideal gas.
#include <cmath>
#include <cstdio>
#include <ctime>
#include <optional>
#include <string>
#include <vector>

#include "commands/scene_specs.h"
#include "common/command.h"
#include "common/error.h"
#include "common/output.h"
#include "models/exact_solution.h"
#include "models/fit_c.h"
#include "models/profile_sampling.h"
#include "models/shooting_solver.h"
#include "runs/jackknife.h"
#include "runs/result_json.h"

namespace knudsen::commands {
namespace {

using models::ProfilePoint;

// C's one error, meta.fit.C_err: the jackknife over the MD run's replicas (runs/jackknife.h),
// each left out in turn and the fit made again. The fit's own error from its weights (for the
// uniform fit, from the residuals) stays beside it as C_err_fit. C is converged only when that
// error exists and the profile it was fitted on is settled: its S (meta.observables.spread_S),
// the observable that measures the cluster's shape, converged and stationary.
void replica_error_of_C(nlohmann::json& fit_json, const models::FitResult& fit,
                        const models::HydroProblem& scene, const runs::MdResult& md,
                        models::FitWeights weights) {
  // A result with a profile alone (no replica records, e.g. a synthetic one) has no jackknife.
  std::vector<runs::ReplicaRecord> records;
  try {
    records = runs::read_md_result(md.path, runs::MdContent::Records).records;
  } catch (const UsageError&) {
  }
  const auto C_without = records.size() < 2
                             ? std::vector<double>{}
                             : runs::leave_one_out(md, records, [&](const std::vector<double>& n) {
                                 return models::fit_C(scene, {md.x, n, md.n_err}, weights).C;
                               });
  fit_json["C_err"] = number_or_null(runs::jackknife_error(C_without));
  fit_json["C_err_definition"] =
      "jackknife over the MD replicas: sqrt((R-1)/R sum_j (C_j - mean)^2), C_j fitted with "
      "replica j left out; C_err_fit is the fit's own error from its weights";
  fit_json["C_leave_one_out"] = C_without;
  std::vector<std::string> why;
  if (records.size() < 2)
    why.push_back(records.empty() ? "the MD result has no replica records: no jackknife error"
                                  : "one replica: no jackknife error");
  if (fit.at_bound) why.push_back("the fit ran to its bound");
  const nlohmann::json S = md.meta.contains("observables")
                               ? md.meta.at("observables").value("spread_S", nlohmann::json())
                               : nlohmann::json();
  if (!S.is_object())
    why.push_back("the MD run has no summary of S");
  else if (!S.value("converged", false))
    why.push_back("the profile's S is not converged (" +
                  S.value("not_converged_because", std::string("?")) + ")");
  fit_json["converged"] = why.empty();
  std::string reason;
  for (const auto& w : why) reason += (reason.empty() ? "" : "; ") + w;
  if (!why.empty()) fit_json["not_converged_because"] = reason;
}

nlohmann::json profile_json(const std::vector<ProfilePoint>& pts,
                            std::vector<std::vector<double>>& cols) {
  cols.assign(6, {});
  for (const auto& pt : pts) {
    for (auto [k, v] :
         {std::pair{0, pt.x}, {1, pt.n}, {2, pt.T}, {3, pt.Phi}, {4, pt.kappa}, {5, pt.lnT}})
      cols[k].push_back(v);
  }
  return {{"x", cols[0]},   {"n", cols[1]},     {"T", cols[2]},
          {"Phi", cols[3]}, {"kappa", cols[4]}, {"lnT", cols[5]}};
}

int run_hydro(int argc, char** argv) {
  const Params params = Params::parse("hydro", scene_specs("hydro"), argc, argv);
  const engine::System sys = check_continuum_scene(params);
  const models::Model model = models::parse_model(params.text("model"));
  const double L = sys.L_over_d();
  const long long N = sys.N;
  if (model == models::Model::Vdw)
    require(static_cast<double>(N) < L, "N",
            "< L/d = " + to_text(L) + " for the vdw model (room to move)", std::to_string(N));
  require(params.has("C") != params.has("fit"), "C",
          "given, or else --fit MD.json (exactly one of them)",
          params.has("C") ? "both" : "neither");
  if (params.has("C")) require(params.real("C") >= 0, "C", ">= 0", to_text(params.real("C")));
  const double rtol = params.real("rtol");
  require(rtol >= 1e-14 && rtol <= 1e-2, "rtol", "in [1e-14, 1e-2]", to_text(rtol));
  std::optional<runs::MdResult> md;
  if (params.has("fit")) {
    try {
      md = runs::read_md_result(params.text("fit"));
    } catch (const UsageError& e) {
      throw UsageError(
          std::string("parameter fit must be a `knudsen md` JSON with a density profile: ") +
          e.what());
    }
  }
  check_writable(params.text("out"), "--out");
  if (params.has("csv")) check_writable(params.text("csv"), "--csv");

  models::HydroProblem pb;
  pb.model = model;
  pb.N = N;
  pb.L = L;
  pb.epsilon = models::epsilon_of(sys.e);
  nlohmann::json meta = provenance("hydro", params, argc, argv);
  if (md) {
    // The fit is made in the MD run's own scene, in the paper's units.
    models::HydroProblem scene = pb;
    scene.N = md->sys.N;
    scene.L = md->sys.L_over_d();
    scene.epsilon = models::epsilon_of(md->sys.e);
    models::FitResult fit;
    const auto weights = params.text("fit-weights") == "uniform" ? models::FitWeights::Uniform
                                                                 : models::FitWeights::Errors;
    try {
      fit = models::fit_C(scene, {md->x, md->n, md->n_err}, weights);
      meta["fit"] = models::to_json(fit);
      replica_error_of_C(meta["fit"], fit, scene, *md, weights);
    } catch (const std::invalid_argument& e) {
      throw UsageError("parameter fit must be a `knudsen md` JSON with a density profile: " +
                       md->path + ": " + e.what());
    }
    pb.C = fit.C;
    if (fit.at_bound)
      std::fprintf(stderr,
                   "hydro: the fit of C ran to the bound C = %.3g of its bracket [%g, %g]: no C "
                   "of the model fits %s (meta.fit.at_bound; checks and claims on it fail or "
                   "are not settled)\n",
                   fit.C, fit.C_lo, fit.C_hi, md->path.c_str());
  } else {
    pb.C = params.real("C");
  }

  const int points = static_cast<int>(params.integer("points"));
  std::vector<ProfilePoint> pts;
  const std::clock_t start = std::clock();
  // What both methods give: the profile and the solution's scalars.
  auto sample = [&](const auto& sol) {
    pts = models::sample_profile([&](double x) { return sol.at_position(x); }, L, points);
    meta["n0"] = sol.n0();
    meta["Phi0"] = sol.Phi0();
    meta["p"] = sol.p();
    meta["T_L"] = sol.T_L();
  };
  if (params.text("method") == "exact") {
    const models::ExactSolution sol(pb);
    sample(sol);
    meta["lnT_L"] = sol.lnT_L();
    meta["x1"] = nullptr;  // T̃ > 0 up to the wall (see paper/exact_solution.tex)
    if (auto xr = sol.x_below_roundoff()) meta["x_T_below_roundoff"] = *xr;
    meta["steps"] = 0;
    meta["function_evaluations"] = 0;
  } else {
    const models::ShootingSolution sol(pb, models::ShootingOptions{rtol});
    sample(sol);
    meta["lnT_L"] = std::log(sol.T_L());
    if (auto x1 = sol.x1()) {
      meta["x1"] = *x1;
      meta["x1_reason"] =
          sol.stop_reason() == models::StopReason::TemperatureZero ? "T=0" : "Phi=0";
    } else {
      meta["x1"] = nullptr;
    }
    meta["mass"] = sol.total_mass();
    meta["steps"] = sol.work().steps;
    meta["function_evaluations"] = sol.work().function_evaluations;
    meta["outer_iterations"] = sol.work().outer_iterations;
    meta["inner_iterations"] = sol.work().inner_iterations;
  }
  meta["cpu_seconds"] = static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
  meta["C"] = pb.C;
  meta["s"] = pb.s();
  meta["epsilon"] = pb.epsilon;
  meta["L_over_d"] = L;

  std::vector<std::vector<double>> cols;
  nlohmann::json out = {{"meta", meta}, {"profile", profile_json(pts, cols)}};
  if (params.has("csv"))
    write_file_atomically(
        params.text("csv"),
        csv_table({"knudsen hydro: x in d, n in 1/d, T in T0", "C = " + to_text(pb.C)},
                  {"x", "n", "T", "Phi", "kappa", "lnT"},
                  {&cols[0], &cols[1], &cols[2], &cols[3], &cols[4], &cols[5]}));
  write_file_atomically(params.text("out"), dump_json(out));
  return 0;
}

CommandRegistration reg{"hydro", "steady state of the hydrodynamic model (exact or shooting)",
                        &run_hydro};

}  // namespace
}  // namespace knudsen::commands
