#pragma once
// Numbers the figure captions quote beyond the other report numbers: per MD scene the tube
// length in d, the averaging time per replica and the trace interval; the configurations of
// Fig. 1(a, b); the collision of Fig. 2; and the fits of C made on each scene alone, side by side
// (\kn{cfits}{table}). The plan's "figures" section names the data: {"configurations": STEM,
// "collision": STEM}; the fits are those of "claims"."C".
#include <nlohmann/json.hpp>

#include "analysis/checks.h"
#include "report/latex_numbers.h"

namespace knudsen::report {

void figure_numbers(LatexNumbers& out, const nlohmann::json& plan,
                    const analysis::DataLocation& where);

}  // namespace knudsen::report
