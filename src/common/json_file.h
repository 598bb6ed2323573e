#pragma once
// Reading a JSON file the user names (a scene, an md result, a check plan). Every failure, from a
// missing file to a number the parser cannot hold (1E30049551 overflows nlohmann's parser with
// out_of_range, not parse_error), becomes one UsageError naming the file.
#include <nlohmann/json.hpp>
#include <string>

namespace knudsen {

// `what` names the file's role in the message ("scene file", "input"); `comments` allows /* */
// and // comments (scene files).
nlohmann::json read_json_file(const std::string& path, const std::string& what,
                              bool comments = false);

// The JSON value at a pointer such as "/meta/C"; UsageError naming `path` (the file it was read
// from) if it is absent.
nlohmann::json value_at(const nlohmann::json& j, const std::string& pointer,
                        const std::string& path);

// The number at a pointer, NaN where it is absent or not a number (null included).
double number_at(const nlohmann::json& j, const std::string& pointer);

}  // namespace knudsen
