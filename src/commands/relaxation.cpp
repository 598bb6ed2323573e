// knudsen relaxation: how long each observable of an md run takes to reach its steady value
// from the run's initial condition (runs/relaxation.h), and the transient that asks for. It reads
// a run made with --transient 0 and many replicas.
#include "runs/relaxation.h"

#include <cmath>
#include <limits>

#include "common/command.h"
#include "common/error.h"
#include "common/output.h"
#include "common/params.h"
#include "runs/result_json.h"
#include "runs/summaries.h"

namespace knudsen {
namespace {

int run_relaxation(const Params& p, int argc, char** argv) {
  const std::string in = p.text("in");
  const runs::MdResult m = runs::read_md_result(in, runs::MdContent::Records);
  const auto& params = m.meta.at("params");
  const double transient = params.value("transient", std::numeric_limits<double>::quiet_NaN());
  if (transient != 0)
    throw UsageError("parameter in: " + in +
                     " must average from its start (made with --transient 0; it has " +
                     to_text(transient) + ")");
  check_writable(p.text("out"), "--out");
  const double t0 = m.sys.t0(), bin = params.at("bin").get<double>();

  nlohmann::json j;
  j["meta"] = provenance("relaxation", p, argc, argv);
  j["meta"]["source"] = in;
  j["meta"]["init"] = params.value("init", std::string("?"));
  j["meta"]["replicas"] = m.records.size();
  j["meta"]["definition"] =
      "windows of batches [0,1), [1,2), [2,4), ... since the start, each the mean over the "
      "replicas of their summaries over those batches with the standard error s/sqrt(R); fit "
      "y = y_inf + A exp(-(t/tau)^beta) to the windows' averages, the accepted region where "
      "chi^2 <= chi^2_min + 4 max(1, chi^2_red); relax_time = tau K^(1/beta) over that region, the "
      "time to fall to exp(-K) of the amplitude (K below); times in t0";
  j["meta"]["rule"] =
      "transient_needed = the upper end of relax_time (K = " + to_text(runs::kTransientTaus) +
      ") when |A| >= " + to_text(runs::kSignificant) +
      " sigma_A and the region lies inside the grid; the first window when A is "
      "not significant; infinite when the region reaches ten run lengths; an observable with "
      "fewer than five windows with an error is not fitted and asks for none";
  double needed = 0;
  bool fitted = false;
  std::string slowest;
  for (const auto& name : runs::summary_names()) {
    const runs::Relaxation r = runs::relaxation(m.records, m.sys, bin, name);
    nlohmann::json w = {{"t_lo", {}},   {"t_hi", {}},         {"mean", {}},
                        {"error", {}},  {"model", {}},        {"replicas", {}},
                        {"scaled", {}}, {"scaled_error", {}}, {"scaled_model", {}}};
    // The fraction of the fitted amplitude left, (mean - y_inf) / A, so that every scene's
    // relaxation starts at 1 and falls as exp(-t/tau); NaN where the amplitude is not significant.
    const bool no_fit = r.fit.relaxed_at_once || r.fit.unfittable;
    // A number of the fit where there is one (not relaxed at once, not unfittable), else null.
    const auto if_fitted = [no_fit](double x) { return number_or_null(no_fit ? NAN : x); };
    const double A = no_fit ? NAN : r.fit.amplitude;
    for (const auto& x : r.windows) {
      const double model = runs::fitted_window_mean(r.fit, x);
      w["model"].push_back(number_or_null(model));
      w["scaled"].push_back(number_or_null((x.mean - r.fit.y_inf) / A));
      w["scaled_error"].push_back(number_or_null(x.error / std::abs(A)));
      w["scaled_model"].push_back(number_or_null((model - r.fit.y_inf) / A));
      w["t_lo"].push_back(x.t_lo / t0);
      w["t_hi"].push_back(x.t_hi / t0);
      w["mean"].push_back(number_or_null(x.mean));
      w["error"].push_back(number_or_null(x.error));
      w["replicas"].push_back(x.replicas);
    }
    const auto& f = r.fit;
    j["observables"][name] = {
        {"windows", w},
        {"fit",
         {{"tau_t0", if_fitted(f.tau / t0)},
          {"tau_lo_t0", if_fitted(f.tau_lo / t0)},
          {"tau_hi_t0", if_fitted(f.tau_hi / t0)},
          {"beta", if_fitted(f.beta)},
          {"relax_time_t0", {if_fitted(f.relax_lo / t0), if_fitted(f.relax_hi / t0)}},
          {"y_inf", f.y_inf},
          {"amplitude", f.amplitude},
          {"amplitude_err", number_or_null(f.amplitude_err)},
          {"chi2", f.chi2},
          {"dof", f.dof},
          {"state", f.resolved          ? "resolved"
                    : f.relaxed_at_once ? "relaxed at once"
                    : f.unfittable      ? "too few windows with an error to fit (5 needed)"
                                        : "not relaxed"},
          {"transient_needed_t0", number_or_null(f.transient_needed / t0)}}}};
    if (f.unfittable) continue;
    fitted = true;
    if (!(f.transient_needed / t0 <= needed)) needed = f.transient_needed / t0, slowest = name;
  }
  j["transient_needed_t0"] = number_or_null(fitted ? needed : NAN);
  j["slowest"] = fitted ? slowest : "none: no observable could be fitted";
  write_file_atomically(p.text("out"), dump_json(j));
  return 0;
}

using K = ParamKind;
const CommandRegistration reg{
    "relaxation",
    "relaxation times of an md run's observables from its start, and the transient they ask for",
    {{"in", K::Text, nullptr, "a knudsen md result made with --transient 0", {}, false, false},
     {"out", K::Text, nullptr, "the windows, fits and transient (JSON)", {}, false, false}},
    &run_relaxation};

}  // namespace
}  // namespace knudsen
