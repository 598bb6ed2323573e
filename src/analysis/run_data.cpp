#include "analysis/run_data.h"

#include <cmath>
#include <cstdio>

#include "common/error.h"
#include "common/output.h"
#include "runs/result_json.h"

namespace knudsen::analysis {
namespace {

std::vector<double> column(const nlohmann::json& j, const char* name, const std::string& path,
                           bool required = true) {
  if (!j.contains(name)) {
    if (required) throw UsageError(path + ": no profile column \"" + name + "\"");
    return {};
  }
  return numbers_or_nan(j.at(name));
}

}  // namespace

MdResult load_md(const std::string& path) {
  return runs::read_md_result(path, runs::MdContent::Profiles);
}

ModelData load_model(const std::string& path) {
  const nlohmann::json j = read_json_file(path, "data file");
  ModelData m;
  m.path = path;
  m.meta = value_at(j, "/meta", path);
  m.sys = runs::system_from_params(value_at(m.meta, "/params", path), path);
  if (!(m.sys.d > 0)) throw UsageError(path + ": the pipeline needs rods of finite size (d > 0)");
  const auto& p = value_at(j, "/profile", path);
  m.x = column(p, "x", path);
  m.n = column(p, "n", path);
  m.T = column(p, "T", path);
  m.kappa = column(p, "kappa", path, false);
  if (m.x.size() < 2 || m.n.size() != m.x.size() || m.T.size() != m.x.size())
    throw UsageError(path + ": profile columns x, n, T must have the same length (at least 2)");
  return m;
}

std::string fit_at_bound(const ModelData& m) {
  if (!m.meta.contains("fit") || !m.meta.at("fit").value("at_bound", false)) return "";
  char c[32];
  std::snprintf(c, sizeof c, "%.3g", m.meta.value("C", NAN));
  return "the fit of C in " + m.path + " ran to its bound C = " + c +
         ": no C of the model fits that MD profile";
}

}  // namespace knudsen::analysis
