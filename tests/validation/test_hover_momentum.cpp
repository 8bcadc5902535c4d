// docs/validation.md item 6 at section level: blade-element thrust with uniform inflow in hover,
// linear twist, no tip loss (Johnson 1980, sec. 2.4; Leishman 2006, ch. 3):
//   CT/sigma = (a/2) [theta_0.75 / 3 - lambda / 2],   lambda = sqrt(CT/2).
// The section loads are integrated over 0 <= x <= 1 by Gauss-Legendre quadrature; thrust in
// model units converts by T = (CT/sigma) gamma Nb / (3 a) (docs/model.md section 1).
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <numbers>
#include <vector>

#include "rotorstudio/aero/quasi_steady.hpp"
#include "rotorstudio/inflow/momentum_inflow.hpp"

namespace {

namespace aero = rotorstudio::aero;

struct Quadrature {
  std::vector<double> nodes, weights;  // on [0, 1]
};

// Gauss-Legendre points by Newton's method on P_n (Golub-Welsch not needed for small n).
Quadrature gaussLegendre(std::size_t n) {
  Quadrature q;
  for (std::size_t i = 0; i < n; ++i) {
    const double nd = static_cast<double>(n);
    double t = std::cos(std::numbers::pi * (static_cast<double>(i) + 0.75) / (nd + 0.5));
    double derivative = 0.0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      double p0 = 1.0, p1 = t;
      for (std::size_t k = 2; k <= n; ++k) {
        const double kd = static_cast<double>(k);
        const double p2 = ((2.0 * kd - 1.0) * t * p1 - (kd - 1.0) * p0) / kd;
        p0 = p1;
        p1 = p2;
      }
      derivative = nd * (t * p1 - p0) / (t * t - 1.0);
      const double step = p1 / derivative;
      t -= step;
      if (std::abs(step) < 1e-16)
        break;
    }
    q.nodes.push_back(0.5 * (1.0 + t));
    q.weights.push_back(1.0 / ((1.0 - t * t) * derivative * derivative));  // 2/(...) * 1/2
  }
  return q;
}

struct HoverCase {
  double solidity;
  double theta75;  // rad
  double twist;    // rad, root to tip (linear)
};

// CT from the closed form: with L = sqrt(CT/2), 2 L^2 + (sigma a / 4) L - sigma a theta75 / 6 = 0.
double closedFormCt(const HoverCase& h, double a) {
  const double b = h.solidity * a / 4.0;
  const double l = (-b + std::sqrt(b * b + 8.0 * h.solidity * a * h.theta75 / 6.0)) / 4.0;
  return 2.0 * l * l;
}

// CT/sigma from the integrated section thrust (out-of-plane load) at uniform inflow lambda.
double bladeElementCtOverSigma(const HoverCase& h, double lambda, const aero::Airfoil& airfoil,
                               const aero::SectionScaling& scaling) {
  const Quadrature q = gaussLegendre(15);
  double thrust_per_blade = 0.0;
  for (std::size_t i = 0; i < q.nodes.size(); ++i) {
    const double x = q.nodes[i];
    const aero::SectionFlow flow{x, lambda, h.theta75 + h.twist * (x - 0.75)};
    thrust_per_blade += q.weights[i] * aero::quasiSteadyLoads(flow, airfoil, scaling).out_of_plane;
  }
  return thrust_per_blade * 3.0 * scaling.lock_lift_slope / scaling.lock_number;
}

TEST(HoverMomentum, GlauertSolverGivesSqrtHalfCtInHover) {
  for (const double ct : {1e-6, 0.001, 0.0049, 0.02}) {
    const auto s = rotorstudio::inflow::solveMomentumInflow(ct, 0.0, 0.0);
    ASSERT_TRUE(s.converged);
    EXPECT_NEAR(s.lambda, std::sqrt(ct / 2.0), 1e-12);
    EXPECT_NEAR(s.induced_lambda, s.lambda, 1e-15);
  }
}

// In the small-angle regime the closed form is exact for the blade element model: tiny pitch and
// solidity make theta, lambda = O(1e-4), so the neglected terms (U^2 - x^2, cos phi, atan) are
// O(1e-8). Drag is zero because the closed form has no profile-drag thrust; tip Mach zero
// because it is incompressible.
TEST(HoverMomentum, BladeElementThrustMatchesClosedFormForLinearTwist) {
  aero::Airfoil airfoil;
  airfoil.cd0 = 0.0;
  airfoil.cd2 = 0.0;
  aero::SectionScaling scaling;
  scaling.tip_mach = 0.0;
  scaling.lock_lift_slope = 5.7;  // gamma's a differs from the airfoil's: the result must not care
  for (const HoverCase h :
       {HoverCase{1e-4, 1e-4, 0.0}, HoverCase{2e-4, 1.5e-4, -1e-4}, HoverCase{1e-4, 2e-4, -3e-4}}) {
    const double a = airfoil.lift_slope;
    const double ct = closedFormCt(h, a);
    const auto inflow = rotorstudio::inflow::solveMomentumInflow(ct, 0.0, 0.0);
    ASSERT_TRUE(inflow.converged);
    const double expected = (a / 2.0) * (h.theta75 / 3.0 - inflow.lambda / 2.0);
    ASSERT_NEAR(expected, ct / h.solidity, 1e-12 * expected);  // the closed form is consistent
    const double computed = bladeElementCtOverSigma(h, inflow.lambda, airfoil, scaling);
    EXPECT_NEAR(computed, expected, 1e-6 * expected) << "theta75 " << h.theta75;
  }
}

// At the baseline's realistic loading (theta75 = 8 deg, sigma = 0.07, -8 deg twist) the exact
// angles, the resultant speed and the profile drag change the thrust by +0.4 % from the
// small-angle value: the two agree within 1 %.
TEST(HoverMomentum, BladeElementThrustNearClosedFormAtBaselineLoading) {
  const aero::Airfoil airfoil;
  aero::SectionScaling scaling;
  scaling.tip_mach = 0.0;
  const double deg = std::numbers::pi / 180.0;
  const HoverCase h{0.07, 8.0 * deg, -8.0 * deg};
  const double ct = closedFormCt(h, airfoil.lift_slope);
  const double lambda = rotorstudio::inflow::solveMomentumInflow(ct, 0.0, 0.0).lambda;
  const double computed = bladeElementCtOverSigma(h, lambda, airfoil, scaling);
  EXPECT_NEAR(computed / (ct / h.solidity), 1.0, 0.01);
}

}  // namespace
