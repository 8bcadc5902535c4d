// JacobianFactor (jacobian_factor.hpp): the sparse factorisation of a FET-like periodic block
// band against the dense one, singular bands, bad sizes.
#include <gtest/gtest.h>

#include <cstdlib>
#include <stdexcept>

#include <Eigen/Core>

#include "rotorstudio/response/jacobian_factor.hpp"

namespace {

using rotorstudio::response::JacobianFactor;

// A FET Jacobian's pattern: elements of order + 1 nodes sharing their end nodes, the last element
// wrapping to node 0, n coordinates per node; random blocks on a dominant diagonal.
Eigen::MatrixXd periodicBand(int elements, int order, int n, unsigned seed) {
  std::srand(seed);
  const int nodes = elements * order;
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(n * nodes, n * nodes);
  for (int e = 0; e < elements; ++e) {
    for (int a = 0; a <= order; ++a) {
      for (int b = 0; b <= order; ++b) {
        const int row = (e * order + a) % nodes, col = (e * order + b) % nodes;
        j.block(row * n, col * n, n, n) += Eigen::MatrixXd::Random(n, n);
      }
    }
  }
  j.diagonal().array() += 4.0 * n;
  return j;
}

TEST(JacobianFactor, BandedAndDenseSolveAlike) {
  const Eigen::MatrixXd j = periodicBand(12, 5, 9, 7);
  const Eigen::VectorXd rhs = Eigen::VectorXd::LinSpaced(j.rows(), -1.0, 2.0);
  JacobianFactor banded, dense;
  ASSERT_TRUE(banded.compute(j, JacobianFactor::Structure::kBanded));
  ASSERT_TRUE(dense.compute(j, JacobianFactor::Structure::kDense));
  EXPECT_EQ(banded.rows(), 540);
  EXPECT_EQ(banded.structure(), JacobianFactor::Structure::kBanded);
  EXPECT_EQ(dense.structure(), JacobianFactor::Structure::kDense);
  const Eigen::VectorXd x = banded.solve(rhs), y = dense.solve(rhs);
  EXPECT_LT((j * x - rhs).norm() / rhs.norm(), 1e-13);
  EXPECT_LT((x - y).norm() / y.norm(), 1e-12);
  // Refactorised for another matrix of the other structure, the same object follows it.
  const Eigen::MatrixXd other = periodicBand(4, 3, 2, 11);
  ASSERT_TRUE(banded.compute(other, JacobianFactor::Structure::kDense));
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(other.rows());
  EXPECT_LT((other * banded.solve(b) - b).norm() / b.norm(), 1e-13);
}

TEST(JacobianFactor, SingularBandIsReported) {
  Eigen::MatrixXd j = periodicBand(6, 4, 3, 3);
  j.row(5).setZero();  // an equation without unknowns
  JacobianFactor f;
  EXPECT_FALSE(f.compute(j, JacobianFactor::Structure::kBanded));
  EXPECT_THROW(f.solve(Eigen::VectorXd::Ones(j.rows())), std::logic_error);
}

TEST(JacobianFactor, BadSizesThrow) {
  JacobianFactor f;
  EXPECT_EQ(f.rows(), 0);
  EXPECT_THROW(f.compute(Eigen::MatrixXd::Identity(3, 4), JacobianFactor::Structure::kBanded),
               std::invalid_argument);
  ASSERT_TRUE(f.compute(Eigen::MatrixXd::Identity(3, 3), JacobianFactor::Structure::kBanded));
  EXPECT_THROW(f.solve(Eigen::VectorXd::Ones(4)), std::invalid_argument);
}

}  // namespace
