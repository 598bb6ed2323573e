#pragma once
// The steady-state hydrodynamic problem of Sec. III in the dimensionless variables of Eq. (8):
// x̃ = x/d, ñ = n d, T̃ = T/T0. Two constitutive closures share one code path:
//   vdw   (the paper):        p̃ = ñT̃/(1-ñ), κ̃ = T̃^½/(1-ñ), Ĩ = Cε ñ²T̃^{3/2}/(1-ñ)
//   ideal (Du–Li–Kadanoff):   p̃ = ñT̃,       κ̃ = T̃^½,       Ĩ = Cε ñ²T̃^{3/2}
// Both are the same law with an excluded length b per particle (b = 1 or 0), which is how the
// exact solution and the shooting solver treat them.
#include <string>

namespace knudsen::models {

enum class Model { Vdw, Ideal };

Model parse_model(const std::string& name);  // "vdw" | "ideal"
const char* model_name(Model m);

struct HydroProblem {
  Model model = Model::Vdw;
  long long N = 187;   // number of particles
  double L = 1000;     // tube length in units of d (L̃ = L/d)
  double epsilon = 0;  // 1 - e², the energy lost per collision
  double C = 0;        // C2/C1 of Eq. (10), the model's only fit parameter

  double excluded() const { return model == Model::Vdw ? 1.0 : 0.0; }
  // s = sqrt(2Cε): the first integral reads Φ̃² = s²p̃²(T̃ - T̃_L).
  double s() const;
};

// 1 - e² computed without cancellation for e close to 1.
double epsilon_of(double e);

// The local laws, as functions of the constant pressure p̃ and the temperature T̃.
double density(Model m, double p, double T);       // ñ(T̃), Eq. (12)
double conductivity(Model m, double p, double T);  // κ̃, Eq. (15)
double pressure(Model m, double n, double T);      // p̃(ñ, T̃), Eq. (9)

}  // namespace knudsen::models
