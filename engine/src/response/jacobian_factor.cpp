#include "rotorstudio/response/jacobian_factor.hpp"

#include <stdexcept>

namespace rotorstudio::response {

bool JacobianFactor::compute(const Eigen::MatrixXd& j, Structure structure) {
  if (j.rows() != j.cols())
    throw std::invalid_argument("JacobianFactor::compute: the Jacobian must be square");
  structure_ = structure;
  rows_ = j.rows();
  if (structure == Structure::kDense) {
    dense_.compute(j);
    regular_ = true;
    return regular_;
  }
  // Exact zeros dropped only (SparseLU copies the matrix it factorises).
  Eigen::SparseMatrix<double> banded = j.sparseView(1.0, 0.0);
  banded.makeCompressed();
  sparse_.compute(banded);
  regular_ = sparse_.info() == Eigen::Success;
  return regular_;
}

Eigen::VectorXd JacobianFactor::solve(const Eigen::VectorXd& rhs) const {
  if (rhs.size() != rows_)
    throw std::invalid_argument("JacobianFactor::solve: the right-hand side has the wrong size");
  if (!regular_)
    throw std::logic_error("JacobianFactor::solve: the last factorisation failed");
  if (structure_ == Structure::kDense)
    return dense_.solve(rhs);
  return sparse_.solve(rhs);
}

}  // namespace rotorstudio::response
