#include "common/output.h"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

#include "common/error.h"
#include "common/version.h"

namespace knudsen {

const char* version() {
  return KNUDSEN_VERSION;
}

void check_writable(const std::string& path, const std::string& flag) {
  const std::string probe = path + ".probe." + std::to_string(::getpid());
  std::FILE* f = std::fopen(probe.c_str(), "w");
  if (!f)
    throw UsageError("flag " + flag + ": cannot create " + path + " (" + std::strerror(errno) +
                     ")");
  std::fclose(f);
  std::remove(probe.c_str());
}

void write_file_atomically(const std::string& path, const std::string& contents) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << contents;
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      throw std::runtime_error("cannot write " + tmp);
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot rename " + tmp + " to " + path + ": " + std::strerror(errno));
  }
}

nlohmann::json provenance(const std::string& command, const Params& params, int argc, char** argv) {
  nlohmann::json meta;
  meta["command"] = command;
  meta["version"] = version();
  meta["params"] = params.to_json();
  std::vector<std::string> args(argv, argv + argc);
  meta["argv"] = args;
  return meta;
}

std::string csv_table(const std::vector<std::string>& comment,
                      const std::vector<std::string>& names,
                      const std::vector<const std::vector<double>*>& columns) {
  std::ostringstream os;
  os.precision(17);
  for (const auto& c : comment) os << "# " << c << "\n";
  for (size_t j = 0; j < names.size(); ++j) os << (j ? "," : "") << names[j];
  os << "\n";
  const size_t rows = columns.empty() ? 0 : columns.front()->size();
  for (size_t i = 0; i < rows; ++i) {
    for (size_t j = 0; j < columns.size(); ++j) os << (j ? "," : "") << (*columns[j])[i];
    os << "\n";
  }
  return os.str();
}

std::string dump_json(const nlohmann::json& j) {
  return j.dump(1) + "\n";
}

nlohmann::json number_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

nlohmann::json numbers_or_null(const std::vector<double>& v) {
  nlohmann::json a = nlohmann::json::array();
  for (double x : v) a.push_back(number_or_null(x));
  return a;
}

std::vector<double> numbers_or_nan(const nlohmann::json& array) {
  std::vector<double> v;
  for (const auto& x : array)
    v.push_back(x.is_number() ? x.get<double>() : std::numeric_limits<double>::quiet_NaN());
  return v;
}

}  // namespace knudsen
