#pragma once
// Where each MD result of the report comes from (analysis/provenance.h), in the report's words:
// the caption phrase of every run and the title page's account.
#include <map>
#include <string>

#include "analysis/provenance.h"
#include "report/latex_numbers.h"

namespace knudsen::report {

// {stem}{source} for every MD run (a caption phrase), {build}{fidelity} (the level, or "mixed"
// when some runs come from the release and some were run now) and {build}{sources} (the title
// page's account, with a warning when the release's bits are stale).
void provenance_numbers(LatexNumbers& out, const std::map<std::string, analysis::Source>& sources,
                        const std::string& fidelity);

}  // namespace knudsen::report
