#pragma once
// The limits map (analysis/limits_map.h) in the report's words: its tables for gnuplot and the
// numbers of the report's "Beyond the paper".
#include <nlohmann/json.hpp>
#include <string>

#include "report/latex_numbers.h"

namespace knudsen::report {

// The map's table for gnuplot, one row a point (columns in its header), and the boundaries.
std::string map_table(const nlohmann::json& map);
std::string boundary_table(const nlohmann::json& map);

// The report's sentences' numbers, under the stem `stem`.
void map_numbers(const nlohmann::json& map, const std::string& stem, LatexNumbers& out);

}  // namespace knudsen::report
