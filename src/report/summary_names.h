#pragma once
// The names of a run's summaries (runs/summaries.h) in the report's words and symbols.
#include <string>

namespace knudsen::report {

// A summary's name (as md_summary takes it, or "x_cm") in the report's words (LaTeX); any other
// name as text.
std::string summary_latex_name(const std::string& name);

}  // namespace knudsen::report
