// docs/validation.md item 6, trimmed: a very stiff blade in hover with uniform momentum inflow, no
// tip loss and linear twist, trimmed (wind-tunnel trim: thrust and zero 1/rev flapping) to
// CT/sigma; the collective at 0.75 R equals the blade-element momentum result
//   CT/sigma = (a/2) [theta_0.75 / 3 - lambda / 2],  lambda = sqrt(CT/2),
// within 1 % (the strip theory here keeps the exact inflow angle and resultant velocity, which the
// small-angle closed form drops).
#include <gtest/gtest.h>

#include <cmath>

#include "rotorstudio/aeroelastic/rotor_evaluation.hpp"
#include "support/test_rotors.hpp"

using namespace rotorstudio;

TEST(HoverTrim, CollectiveMatchesBladeElementMomentum) {
  auto rotor = test::uniformBlade(1.0, 2.0, 1.0, 1e4, 0.035, 6);
  rotor.root_cutout = 0.0;
  rotor.omega_rad_s = 1.0;  // incompressible
  rotor.airfoil.cd0 = rotor.airfoil.cd2 = 0.0;
  rotor.pretwist = -0.14;
  rotor.flight.advance_ratio = 0.0;
  rotor.flight.trim = model::TrimKind::WindTunnel;
  rotor.flight.shaft_tilt = 0.0;
  rotor.analysis.inflow = model::InflowKind::Uniform;
  rotor.analysis.tip_loss = false;
  rotor.analysis.aerodynamics = model::Aerodynamics::QuasiSteady;
  rotor.analysis.modes = 4;
  const auto e = aeroelastic::evaluateRotor(rotor);
  ASSERT_TRUE(e.converged) << e.failure;

  const double ct = rotor.flight.ct_over_sigma * rotor.solidity, a = rotor.airfoil.lift_slope;
  const double lambda = std::sqrt(ct / 2.0);
  const double theta75 = 3.0 * (2.0 * rotor.flight.ct_over_sigma / a + lambda / 2.0);
  const double trimmed = e.trim.controls.theta0 + 0.75 * rotor.pretwist;
  EXPECT_NEAR(trimmed, theta75, 0.01 * theta75);
  EXPECT_NEAR(e.trim.ct, ct, 1e-8 * ct);
  EXPECT_NEAR(e.trim.controls.theta1c, 0.0, 1e-6);
  EXPECT_NEAR(e.trim.controls.theta1s, 0.0, 1e-6);
  // Hover momentum theory: the induced power factor of uniform inflow is 1 (no tip loss).
  EXPECT_NEAR(e.performance.induced_power_factor, 1.0, 0.02);
}
