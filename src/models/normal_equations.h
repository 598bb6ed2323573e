#pragma once
// The normal equations of a weighted least-squares fit, linearised around parameters p:
// with weighted residuals r_i = (y_i - f_i(p))/σ_i and weighted Jacobian J_ij = ∂f_i/∂p_j / σ_i,
// the Gauss–Newton step solves (JᵀJ) δ = Jᵀr, and (JᵀJ)⁻¹ is the covariance of p when the σ_i
// are the data's standard errors (Birge-scale it by χ²_red when they are not).
#include <Eigen/Dense>

namespace knudsen::models {

struct NormalEquations {
  Eigen::VectorXd step;        // the Gauss–Newton step δ
  Eigen::MatrixXd covariance;  // (JᵀJ)⁻¹
  bool regular = false;        // false: JᵀJ is singular (a parameter the data do not fix)
};

// `jacobian` is bins × parameters, `residuals` one per bin, both already divided by σ.
NormalEquations solve_normal_equations(const Eigen::MatrixXd& jacobian,
                                       const Eigen::VectorXd& residuals);

}  // namespace knudsen::models
