#pragma once
// What a figure-data check measures (analysis/checks.h) in the report's words (LaTeX).
#include <string>

#include "analysis/checks.h"

namespace knudsen::report {

// The quantity of `r` as the report's table of checks names it; an unnamed one as its text.
std::string check_quantity_latex(const analysis::CheckResult& r);

}  // namespace knudsen::report
