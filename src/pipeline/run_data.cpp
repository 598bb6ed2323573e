#include "pipeline/run_data.h"

#include <fstream>
#include <limits>

#include "common/error.h"
#include "common/json_file.h"
#include "common/output.h"
#include "runs/md_output.h"

namespace knudsen::pipeline {
namespace {

std::vector<double> column(const nlohmann::json& j, const char* name, const std::string& path,
                           bool required = true) {
  if (!j.contains(name)) {
    if (required) throw UsageError(path + ": no profile column \"" + name + "\"");
    return {};
  }
  return numbers_or_nan(j.at(name));
}

System system_of(const nlohmann::json& meta, const std::string& path) {
  System s{runs::system_from_params(value_at(meta, "/params", path), path)};
  if (!(s.d > 0)) throw UsageError(path + ": the pipeline needs rods of finite size (d > 0)");
  return s;
}

}  // namespace

nlohmann::json value_at(const nlohmann::json& j, const std::string& pointer,
                        const std::string& path) {
  try {
    return j.at(nlohmann::json::json_pointer(pointer));
  } catch (const nlohmann::json::exception&) {
    throw UsageError(path + ": has no value at " + pointer);
  }
}

MdData load_md(const std::string& path) {
  const nlohmann::json j = read_json_file(path, "data file");
  MdData m;
  m.path = path;
  m.meta = value_at(j, "/meta", path);
  m.sys = system_of(m.meta, path);
  m.bin = value_at(m.meta, "/params/bin", path).get<double>() / m.sys.d;
  const auto& p = value_at(j, "/profile", path);
  m.x = column(p, "x", path);
  m.n = column(p, "n", path);
  m.n_err = column(p, "n_err", path);
  m.T = column(p, "T", path);
  m.T_err = column(p, "T_err", path);
  m.E = column(p, "E_exch", path);
  m.E_err = column(p, "E_exch_err", path);
  // The profile is in units of d for x and 1/d for n.
  for (double& x : m.x) x /= m.sys.d;
  for (double& n : m.n) n *= m.sys.d;
  for (double& n : m.n_err) n *= m.sys.d;
  if (j.contains("trace")) {
    m.trace_t = column(j.at("trace"), "t", path);
    m.trace_x_cm = column(j.at("trace"), "x_cm", path);
  }
  return m;
}

ModelData load_model(const std::string& path) {
  const nlohmann::json j = read_json_file(path, "data file");
  ModelData m;
  m.path = path;
  m.meta = value_at(j, "/meta", path);
  m.sys = system_of(m.meta, path);
  const auto& p = value_at(j, "/profile", path);
  m.x = column(p, "x", path);
  m.n = column(p, "n", path);
  m.T = column(p, "T", path);
  m.kappa = column(p, "kappa", path, false);
  if (m.x.size() < 2 || m.n.size() != m.x.size() || m.T.size() != m.x.size())
    throw UsageError(path + ": profile columns x, n, T must have the same length (at least 2)");
  return m;
}

}  // namespace knudsen::pipeline
