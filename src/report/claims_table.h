#pragma once
// The claims table of the report (docs/claims.md): each claim's row and verdict, and the
// one-commuter table, as LaTeX numbers.
#include <string>
#include <vector>

#include "analysis/claims.h"
#include "report/latex_numbers.h"

namespace knudsen::report {

// The averaging time that would settle a not-settled claim (settling), in words for the table
// (LaTeX); "" when none would.
std::string settling_time(const analysis::Claim& c);

// The table body (one row per claim: statement & measured & value +- error & allowed & verdict
// and route) as \kn{claims}{table}, the counts of each verdict as \kn{claims}{confirmed} etc.,
// and each claim's verdict and route as \kn{claims}{<key>} and \kn{claims}{<key>route}: the
// one source of every verdict word of the report.
void claims_numbers(LatexNumbers& out, const std::vector<analysis::Claim>& claims);

// The one-commuter state of every MD scene beside the unconditional values: per scene
// \kn{<stem>}{ndilone}, \kn{<stem>}{Tdilone}, \kn{<stem>}{highfrac}, and the table
// \kn{onecommuter}{table}.
void one_commuter_numbers(LatexNumbers& out, const std::vector<analysis::OneCommuterScene>& scenes);

}  // namespace knudsen::report
