#include "rotorstudio/response/lagrange_time_element.hpp"

#include <stdexcept>

#include "response/gauss_quadrature.hpp"

namespace rotorstudio::response {

LagrangeTimeElement::LagrangeTimeElement(int order) : order_(order) {
  if (order < 1)
    throw std::invalid_argument("LagrangeTimeElement: order must be >= 1");
  nodes_ = detail::gaussLobatto(order + 1).points;
  // N_j = prod_{m != j} (xi - xi_m) / (xi_j - xi_m), expanded into powers of xi one factor at a
  // time (the nodes are in [-1, 1]: the coefficients stay of order one up to high orders).
  const Eigen::Index count = nodes_.size();
  coefficients_ = Eigen::MatrixXd::Zero(count, count);
  for (Eigen::Index j = 0; j < count; ++j) {
    Eigen::VectorXd c = Eigen::VectorXd::Zero(count);
    c(0) = 1.0;
    Eigen::Index degree = 0;
    for (Eigen::Index m = 0; m < count; ++m) {
      if (m == j)
        continue;
      const double scale = 1.0 / (nodes_(j) - nodes_(m));
      for (Eigen::Index i = ++degree; i >= 0; --i)  // c <- c (xi - xi_m) scale
        c(i) = ((i > 0 ? c(i - 1) : 0.0) - nodes_(m) * c(i)) * scale;
    }
    coefficients_.row(j) = c.transpose();
  }
}

ShapeValues LagrangeTimeElement::evaluate(double xi) const {
  // Horner's scheme for the value and its first two derivatives at once.
  const Eigen::Index count = nodes_.size();
  ShapeValues s{Eigen::VectorXd(count), Eigen::VectorXd(count), Eigen::VectorXd(count)};
  for (Eigen::Index j = 0; j < count; ++j) {
    double value = coefficients_(j, count - 1), first = 0.0, second = 0.0;
    for (Eigen::Index i = count - 2; i >= 0; --i) {
      second = second * xi + 2.0 * first;
      first = first * xi + value;
      value = value * xi + coefficients_(j, i);
    }
    s.n(j) = value;
    s.dn(j) = first;
    s.ddn(j) = second;
  }
  return s;
}

}  // namespace rotorstudio::response
