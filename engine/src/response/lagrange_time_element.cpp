#include "rotorstudio/response/lagrange_time_element.hpp"

#include <stdexcept>

#include "response/gauss_quadrature.hpp"

namespace rotorstudio::response {

LagrangeTimeElement::LagrangeTimeElement(int order) : order_(order) {
  if (order < 1)
    throw std::invalid_argument("LagrangeTimeElement: order must be >= 1");
  nodes_ = detail::gaussLobatto(order + 1).points;
  const Eigen::Index count = nodes_.size();
  // The barycentric weights w_j = 1 / prod_{m != j} (xi_j - xi_m), and the differentiation
  // matrix D(k, j) = N_j'(xi_k) = (w_j / w_k) / (xi_k - xi_j), D(k, k) = -sum_{j != k} D(k, j)
  // (the shapes sum to one): Berrut & Trefethen 2004, SIAM Review 46, section 9.
  weights_.resize(count);
  for (Eigen::Index j = 0; j < count; ++j) {
    double product = 1.0;
    for (Eigen::Index m = 0; m < count; ++m) {
      if (m != j)
        product *= nodes_(j) - nodes_(m);
    }
    weights_(j) = 1.0 / product;
  }
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(count, count);
  for (Eigen::Index k = 0; k < count; ++k) {
    for (Eigen::Index j = 0; j < count; ++j) {
      if (j != k) {
        d(k, j) = weights_(j) / weights_(k) / (nodes_(k) - nodes_(j));
        d(k, k) -= d(k, j);
      }
    }
  }
  first_ = d.transpose();
  second_ = (d * d).transpose();
}

ShapeValues LagrangeTimeElement::evaluate(double xi) const {
  // N_j by the product formula (exact at the nodes: a factor xi - xi_m vanishes), then its
  // derivatives as the interpolants of N_j' and N_j'' (polynomials of degree <= r, so exactly
  // so): N_j'(xi) = sum_k N_k(xi) N_j'(xi_k). O(r^2) per call.
  const Eigen::Index count = nodes_.size();
  ShapeValues s{Eigen::VectorXd(count), Eigen::VectorXd(count), Eigen::VectorXd(count)};
  for (Eigen::Index j = 0; j < count; ++j) {
    double product = weights_(j);
    for (Eigen::Index m = 0; m < count; ++m) {
      if (m != j)
        product *= xi - nodes_(m);
    }
    s.n(j) = product;
  }
  s.dn.noalias() = first_ * s.n;
  s.ddn.noalias() = second_ * s.n;
  return s;
}

}  // namespace rotorstudio::response
