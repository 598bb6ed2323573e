#include "models/hydro_model.h"

#include <cmath>
#include <stdexcept>

namespace knudsen::models {

Model parse_model(const std::string& name) {
  if (name == "vdw") return Model::Vdw;
  if (name == "ideal") return Model::Ideal;
  throw std::invalid_argument("unknown hydrodynamic model " + name);
}

const char* model_name(Model m) {
  return m == Model::Vdw ? "vdw" : "ideal";
}

double HydroProblem::s() const {
  return std::sqrt(2.0 * C * epsilon);
}

double epsilon_of(double e) {
  return (1.0 - e) * (1.0 + e);
}

double density(Model m, double p, double T) {
  // From p = nT/(1 - b n): n = p/(b p + T), written so that T = 0 gives the close packing.
  return m == Model::Vdw ? p / (p + T) : p / T;
}

double conductivity(Model m, double p, double T) {
  // vdw: T^½/(1-n) with 1-n = T/(p+T), i.e. Eq. (15): T^½ + p T^-½.
  return m == Model::Vdw ? (p + T) / std::sqrt(T) : std::sqrt(T);
}

double pressure(Model m, double n, double T) {
  return m == Model::Vdw ? n * T / (1.0 - n) : n * T;
}

}  // namespace knudsen::models
