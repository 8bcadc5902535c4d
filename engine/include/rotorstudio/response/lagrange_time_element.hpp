#pragma once
// LagrangeTimeElement: the Lagrange shape functions of one finite element in time, order r >= 1
// (r + 1 nodes), on the reference interval xi in [-1, 1]. The nodes are the Gauss-Lobatto-Legendre
// points (both end points and the r - 1 roots of P_r'): better conditioned than equally spaced
// nodes at high order, and the points where the Galerkin solution is superconvergent (Hulme 1972,
// Math. Comp. 26; Borri 1986, Comput. Math. Appl. 12A). Node 0 is xi = -1, node r is xi = +1, so
// consecutive elements share their end nodes (C0 continuity).
#include <Eigen/Core>

namespace rotorstudio::response {

// The r + 1 shape functions and their first and second derivatives with respect to xi.
struct ShapeValues {
  Eigen::VectorXd n, dn, ddn;
};

class LagrangeTimeElement {
 public:
  // Throws std::invalid_argument if order < 1 (options structs validate first).
  explicit LagrangeTimeElement(int order);

  int order() const { return order_; }
  // The r + 1 node positions in [-1, 1], ascending.
  const Eigen::VectorXd& nodes() const { return nodes_; }

  // N_j(xi), dN_j/dxi, d2N_j/dxi2 for j = 0..r: the values by the product formula (so
  // N_j(xi_k) = delta_jk exactly), the derivatives from them through the nodal differentiation
  // matrices; O(r^2) per call (test_lagrange_time_element). Any real xi.
  ShapeValues evaluate(double xi) const;

 private:
  int order_;
  Eigen::VectorXd nodes_;
  Eigen::VectorXd weights_;  // 1 / prod_{m != j} (xi_j - xi_m)
  // dN'/dN and dN''/dN: row j holds N_j' (N_j'') at the nodes, so that N' = first_ N.
  Eigen::MatrixXd first_, second_;
};

}  // namespace rotorstudio::response
