#pragma once
// The report's relaxation table, from the relaxation runs (knudsen relaxation) of every scene of
// "report"."relaxation" (md stems; data <stem>-relaxation-cluster and -homogeneous):
//   \kn{relax}{table}   per scene and start, tau of each observable in t0 (with its interval),
//                       the transient the slowest asks for, and the scene's own transient;
//   \kn{relax}{taus}    kTransientTaus, the multiple of tau the rule asks for;
//   \kn{relax}{STEMSTART...}  the slowest observable's tau and the needed transient one by one
//                       (\kn{relax}{fig5N187clustertau}, \kn{relax}{fig5N187clusterneeded}).
#include <nlohmann/json.hpp>

#include "pipeline/checks.h"
#include "pipeline/latex_numbers.h"

namespace knudsen::pipeline {

void relaxation_numbers(LatexNumbers& out, const nlohmann::json& plan, const DataLocation& where);

}  // namespace knudsen::pipeline
