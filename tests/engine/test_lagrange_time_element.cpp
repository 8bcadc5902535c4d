// The Lagrange time element's shape functions (lagrange_time_element.hpp): Kronecker at the
// nodes, and exact for every polynomial up to the element's order, with its first two
// derivatives, to round-off also at high orders (a power-series form had lost 6e-8 at order 20).
#include <gtest/gtest.h>

#include <cmath>

#include "rotorstudio/response/lagrange_time_element.hpp"

namespace {

using rotorstudio::response::LagrangeTimeElement;

TEST(LagrangeTimeElement, KroneckerAtTheNodes) {
  for (int order = 1; order <= 20; ++order) {
    const LagrangeTimeElement element(order);
    const Eigen::VectorXd& nodes = element.nodes();
    for (Eigen::Index i = 0; i < nodes.size(); ++i) {
      const auto s = element.evaluate(nodes(i));
      for (Eigen::Index j = 0; j < nodes.size(); ++j)
        EXPECT_NEAR(s.n(j), i == j ? 1.0 : 0.0, 1e-14) << order << " " << i << " " << j;
    }
  }
}

TEST(LagrangeTimeElement, ReproducesPolynomialsAndTheirDerivatives) {
  for (int order = 1; order <= 16; ++order) {
    const LagrangeTimeElement element(order);
    const Eigen::VectorXd& nodes = element.nodes();
    for (int k = 0; k <= order; ++k) {
      for (const double xi : {-1.0, -0.71, 0.0, 0.33, 0.98}) {
        const auto s = element.evaluate(xi);
        double value = 0.0, first = 0.0, second = 0.0;
        for (Eigen::Index j = 0; j < nodes.size(); ++j) {
          const double at_node = std::pow(nodes(j), k);
          value += s.n(j) * at_node;
          first += s.dn(j) * at_node;
          second += s.ddn(j) * at_node;
        }
        const double exact_first = k > 0 ? k * std::pow(xi, k - 1) : 0.0;
        const double exact_second = k > 1 ? k * (k - 1) * std::pow(xi, k - 2) : 0.0;
        EXPECT_NEAR(value, std::pow(xi, k), 1e-12) << order << " " << k << " " << xi;
        EXPECT_NEAR(first, exact_first, 1e-11) << order << " " << k << " " << xi;
        EXPECT_NEAR(second, exact_second, 1e-10) << order << " " << k << " " << xi;
      }
    }
  }
}

}  // namespace
