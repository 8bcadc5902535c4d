#pragma once
// The LU factorisation of a FET Jacobian (fet_solver.hpp), chosen by the Jacobian's structure.
//
// Built from local tangents only, the Jacobian couples each node to the nodes of its own
// elements: a periodic block band (the last element wraps to node 0). Eigen's supernodal SparseLU
// (COLAMD column ordering, partial pivoting) factorises that band in about a third of the dense
// time: 1.4-1.6 ms against 4-5 ms at 540 unknowns (12 elements of order 5, 9 modes; 34 020
// nonzeros; CHANGELOG.md, 0.3.7). Once a system's memory tangents couple distant
// quadrature points the Jacobian is dense, and it is factorised with dense partial pivoting.
// Both give the same corrections to rounding. Not copyable (SparseLU is not).
#include <Eigen/Core>
#include <Eigen/LU>
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>

namespace rotorstudio::response {

class JacobianFactor {
 public:
  enum class Structure { kBanded, kDense };

  // Factorises j (square; std::invalid_argument otherwise). A banded j is read through its
  // nonzero entries (any pattern is factorised correctly; the band is what makes it fast).
  // Returns false when the sparse factorisation meets an exactly zero pivot. The dense one always
  // returns true: a singular dense j shows as non-finite solutions, which the caller checks (and
  // a right-hand side that is zero where j is may still be solved).
  bool compute(const Eigen::MatrixXd& j, Structure structure);

  // J^-1 rhs with the last factorisation. Throws std::invalid_argument if rhs is not of size
  // rows(), std::logic_error if the last compute() returned false.
  Eigen::VectorXd solve(const Eigen::VectorXd& rhs) const;

  // The size of the last computed factorisation, 0 before the first.
  Eigen::Index rows() const { return rows_; }
  // The structure the last factorisation was computed for.
  Structure structure() const { return structure_; }

 private:
  Structure structure_ = Structure::kDense;
  Eigen::Index rows_ = 0;
  bool regular_ = true;  // whether the last compute() succeeded
  Eigen::PartialPivLU<Eigen::MatrixXd> dense_;
  Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> sparse_;
};

}  // namespace rotorstudio::response
