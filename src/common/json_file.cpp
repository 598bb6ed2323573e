#include "common/json_file.h"

#include <cmath>
#include <filesystem>
#include <fstream>

#include "common/error.h"

namespace knudsen {

nlohmann::json read_json_file(const std::string& path, const std::string& what, bool comments) {
  std::ifstream in(path);
  if (!in && !std::filesystem::exists(path))
    throw MissingFile(what + " " + path + " does not exist");
  if (!in) throw UsageError(what + " " + path + " cannot be read");
  try {
    return nlohmann::json::parse(in, nullptr, true, comments);
  } catch (const nlohmann::json::exception& e) {
    throw UsageError(what + " " + path + " is not valid JSON: " + e.what());
  }
}

nlohmann::json value_at(const nlohmann::json& j, const std::string& pointer,
                        const std::string& path) {
  try {
    return j.at(nlohmann::json::json_pointer(pointer));
  } catch (const nlohmann::json::exception&) {
    throw UsageError(path + ": has no value at " + pointer);
  }
}

double number_at(const nlohmann::json& j, const std::string& pointer) {
  const auto p = nlohmann::json::json_pointer(pointer);
  return j.contains(p) && j.at(p).is_number() ? j.at(p).get<double>() : NAN;
}

}  // namespace knudsen
