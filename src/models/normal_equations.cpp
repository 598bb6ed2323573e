#include "models/normal_equations.h"

#include <limits>
#include <stdexcept>

namespace knudsen::models {

NormalEquations solve_normal_equations(const Eigen::MatrixXd& J, const Eigen::VectorXd& r) {
  if (J.rows() != r.size() || J.cols() < 1 || J.rows() < J.cols())
    throw std::invalid_argument("the Jacobian needs one row per residual and no more columns");
  const Eigen::MatrixXd A = J.transpose() * J;
  // LDLT of the symmetric normal matrix; a pivot that vanishes against the largest one means a
  // direction the data leave free.
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(A);
  NormalEquations ne;
  const Eigen::VectorXd d = ldlt.vectorD().cwiseAbs();
  ne.regular = ldlt.info() == Eigen::Success && ldlt.isPositive() && d.maxCoeff() > 0 &&
               d.minCoeff() > 1e-14 * d.maxCoeff();
  const auto n = static_cast<Eigen::Index>(J.cols());
  if (!ne.regular) {
    ne.step = Eigen::VectorXd::Zero(n);
    ne.covariance = Eigen::MatrixXd::Constant(n, n, std::numeric_limits<double>::infinity());
    return ne;
  }
  ne.step = ldlt.solve(J.transpose() * r);
  ne.covariance = ldlt.solve(Eigen::MatrixXd::Identity(n, n));
  return ne;
}

}  // namespace knudsen::models
