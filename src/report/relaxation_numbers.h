#pragma once
// The report's relaxation table, from the relaxation runs (knudsen relaxation) of
// "report"."relaxation", a list of md stems per start ({"cluster": [...], "homogeneous": [...]};
// data <stem>-relaxation-<start>):
//   \kn{relax}{table}   per scene and start, tau of each observable in t0 (with its interval and
//                       beta), the transient the slowest asks for, and the scene's own transient;
//   \kn{relax}{taus}    kTransientTaus, the multiple of tau the rule asks for;
//   \kn{relax}{STEMSTART...}  the slowest observable (slowest), its tau and beta and the needed
//                       transient (\kn{relax}{fig5N187clustertau}, ...clusterneeded).
#include <nlohmann/json.hpp>

#include "analysis/checks.h"
#include "report/latex_numbers.h"

namespace knudsen::report {

void relaxation_numbers(LatexNumbers& out, const nlohmann::json& plan,
                        const analysis::DataLocation& where);

}  // namespace knudsen::report
