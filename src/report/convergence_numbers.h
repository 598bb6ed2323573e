#pragma once
// The report's statements of what is converged, from the runs' own summaries (meta.observables),
// never typed by hand:
//   \kn{FIG}{convergence}  per figure of "report"."figure_scenes" ({"fig4": [md stems], ...}):
//                          a sentence saying, scene by scene, which of the window's density and
//                          temperature and S are converged at this fidelity, and why not;
//   \kn{conv}{table}       rows of the convergence table: per scene of "report"."convergence"
//                          (md stems; data <stem>-convergence, knudsen convergence) and quantity,
//                          the whole run's value and error, converged, and the slopes of both
//                          errors against the averaging time;
//   \kn{conv}{STEMQ...}    those slopes one by one (\kn{conv}{fig5-N187dilutenblk}, ...);
//   \kn{rare}{shares}      rows of the expansion table: per scene of "report"."expansions" (md
//                          stems; data <stem>-expansion-stats, knudsen expansions) the count, the
//                          mean waiting time, and the shares of time, ñ and S during expansions
//                          beyond 0.1 and 0.5 of the free length;
//   \kn{rare}{gas}         rows of the multi-commuter table: per scene of "report"."expansions"
//                          its meta.gas: averaging time, the fraction of it with more than the
//                          commuter in the gas, the independent episodes, their rate per 1e6 t0
//                          (or its 95% bound 3/T when none was seen) and the longest;
//   \kn{gas}{lifetimes}   rows per scene of "report"."expansions" (expansion-stats "gas"):
//                          episodes, rate per 1e6 t0, mean lifetime, mean residual lifetime past
//                          kMerge, cv, mean gap;
//   \kn{gas}{density}     rows: time fraction at k >= 2 (the replicas' scatter its error), the
//                          time average of k - 1, the window density's excess over 1/(L/d - N)
//                          in percent, the window temperature and S during episodes over
//                          outside, the carriers (episodes holding half the time at k >= 2) and
//                          the verdict on one rod over L/d - N;
//   \kn{gas}{STEMkey}     those one by one (count, rate, mean, resid, cv, neps, frac, km,
//                          excess, carriers, settle, verdict);
//   \kn{gas}{scale...}    the lifetimes of the two scenes of "report"."gas_scaling" over one
//                          another beside the inverse ratio of their N epsilon.
#include <nlohmann/json.hpp>

#include "analysis/checks.h"
#include "report/latex_numbers.h"

namespace knudsen::report {

void convergence_numbers(LatexNumbers& out, const nlohmann::json& plan,
                         const analysis::DataLocation& where);

}  // namespace knudsen::report
