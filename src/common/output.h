#pragma once
// Writing results. Every output file is written to a temporary name beside its target and renamed
// into place, so an interrupted or failed run never leaves a truncated file. Every JSON output
// carries a "meta" block from provenance(): the command, every resolved parameter and the build,
// so a run can be repeated from its output alone.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "common/params.h"

namespace knudsen {

void write_file_atomically(const std::string& path, const std::string& contents);

// Fails early (UsageError naming the flag) when `path` cannot be created, before any long run.
void check_writable(const std::string& path, const std::string& flag);

// {"command", "version", "params", "argv"}: the start of every output's "meta".
nlohmann::json provenance(const std::string& command, const Params& params, int argc, char** argv);

// A CSV table with a header line; `comment` lines go first, each prefixed with '#'.
std::string csv_table(const std::vector<std::string>& comment,
                      const std::vector<std::string>& names,
                      const std::vector<const std::vector<double>*>& columns);

// The JSON text of an output; doubles are printed so that they read back bit-identically.
std::string dump_json(const nlohmann::json& j);

// JSON has no NaN or infinity: such values are written as null and read back as NaN.
nlohmann::json number_or_null(double v);
nlohmann::json numbers_or_null(const std::vector<double>& v);
std::vector<double> numbers_or_nan(const nlohmann::json& array);

const char* version();

}  // namespace knudsen
