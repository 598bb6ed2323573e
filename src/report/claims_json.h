#pragma once
// claims.json, the claims table as data (docs/claims.md).
#include <nlohmann/json.hpp>
#include <vector>

#include "analysis/claims.h"

namespace knudsen::report {

// Per claim its key, statement, measured, value, error, converged, allowed interval, verdict,
// route, the values of the sign test and the time to settle; `one_commuter` is its
// "one_commuter" section (one_commuter_json).
nlohmann::json claims_json(const std::vector<analysis::Claim>& claims, nlohmann::json one_commuter);

// Per MD scene its one-commuter state: the share of the time kept, the fraction at k >= 2, the
// dilute density and temperature with each replica's own value, and the predictions.
nlohmann::json one_commuter_json(const std::vector<analysis::OneCommuterScene>& scenes);

}  // namespace knudsen::report
