#include "runs/md_result.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "common/json_file.h"
#include "common/output.h"
#include "runs/md_output.h"

namespace knudsen::runs {
namespace {

std::vector<double> column(const nlohmann::json& table, const char* name, const std::string& path,
                           const char* where) {
  if (!table.contains(name) || !table.at(name).is_array())
    throw UsageError(path + ": no " + where + " column \"" + name + "\"");
  return numbers_or_nan(table.at(name));
}

void scale(std::vector<double>& v, double factor) {
  for (double& x : v) x *= factor;
}

void read_profiles(MdResult& m, const nlohmann::json& j) {
  const auto& s = m.sys;
  if (!(s.d > 0)) throw UsageError(m.path + ": the paper's units need rods of finite size (d > 0)");
  const auto& p = value_at(j, "/profile", m.path);
  if (!p.is_object()) throw UsageError(m.path + ": \"profile\" is not an object");
  m.x = column(p, "x", m.path, "profile");
  m.n = column(p, "n", m.path, "profile");
  m.n_err = column(p, "n_err", m.path, "profile");
  m.T = column(p, "T", m.path, "profile");
  m.T_err = column(p, "T_err", m.path, "profile");
  m.u = column(p, "u", m.path, "profile");
  m.u_err = column(p, "u_err", m.path, "profile");
  m.E = column(p, "E_exch", m.path, "profile");
  m.E_err = column(p, "E_exch_err", m.path, "profile");
  for (const auto* c : {&m.n, &m.n_err, &m.T, &m.T_err, &m.u, &m.u_err, &m.E, &m.E_err})
    if (c->size() != m.x.size())
      throw UsageError(m.path + ": the profile columns must have one length");
  if (m.x.size() < 2 || !std::is_sorted(m.x.begin(), m.x.end()))
    throw UsageError(m.path + ": profile x must hold at least 2 increasing bin centres");
  const double bin = value_at(m.meta, "/params/bin", m.path).is_number()
                         ? value_at(m.meta, "/params/bin", m.path).get<double>()
                         : NAN;
  if (!(bin > 0)) throw UsageError(m.path + ": meta.params.bin must be a number > 0");
  m.bin = bin / s.d;
  const double tau = s.d / std::sqrt(s.T0);
  scale(m.x, 1 / s.d);
  scale(m.n, s.d);
  scale(m.n_err, s.d);
  scale(m.T, 1 / s.T0);
  scale(m.T_err, 1 / s.T0);
  scale(m.u, 1 / std::sqrt(s.T0));
  scale(m.u_err, 1 / std::sqrt(s.T0));
  scale(m.E, s.d * tau / s.T0);
  scale(m.E_err, s.d * tau / s.T0);
  if (j.contains("trace")) {
    m.trace_t = column(j.at("trace"), "t", m.path, "trace");
    m.trace_x_cm = column(j.at("trace"), "x_cm", m.path, "trace");
    scale(m.trace_x_cm, 1 / s.d);
  }
}

void read_records(MdResult& m, const nlohmann::json& j) {
  if (!j.contains("replicas") || !j.at("replicas").is_array())
    throw UsageError(m.path + ": is not a knudsen md result (no replicas)");
  for (const auto& r : j.at("replicas"))
    m.records.push_back(record_from_json(r, m.path, m.sys.t0()));
}

}  // namespace

MdResult read_md_result(const std::string& path, MdContent content) {
  return md_result_from_json(read_json_file(path, "md result"), path, content);
}

MdResult md_result_from_json(const nlohmann::json& j, const std::string& path, MdContent content) {
  MdResult m;
  m.path = path;
  if (!j.is_object()) throw UsageError(path + ": is not a knudsen md result (not an object)");
  m.meta = value_at(j, "/meta", path);
  m.sys = system_from_params(value_at(m.meta, "/params", path), path);
  try {
    m.sys.validate();
  } catch (const UsageError& e) {
    throw UsageError(path + ": meta.params: " + e.what());
  }
  if (content == MdContent::Profiles)
    read_profiles(m, j);
  else
    read_records(m, j);
  return m;
}

}  // namespace knudsen::runs
