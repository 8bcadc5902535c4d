// docs/validation.md item 7: rigid flapping with uniform inflow, nu = 1 (a stiff blade hinged at
// e = 0), quasi-steady aerodynamics, no root cut-out, no tip loss, negligible Mach number, at
// mu = 0.15: the periodic FET response of the full model against the closed-form flapping
// coefficients (Johnson 1980, ch. 5), within 2 %. This checks the airload kinematics and signs
// (U_T, U_P, pitch, the mu beta cos psi term) through the response solver.
#include <gtest/gtest.h>

#include <cmath>

#include "rotorstudio/aeroelastic/blade_airloads.hpp"
#include "rotorstudio/aeroelastic/blade_response_system.hpp"
#include "rotorstudio/inflow/uniform_inflow.hpp"
#include "rotorstudio/loads/harmonics.hpp"
#include "rotorstudio/response/fet_solver.hpp"
#include "support/blade_setup.hpp"
#include "support/test_rotors.hpp"

using namespace rotorstudio;

TEST(RigidFlapping, FetResponseMatchesClosedFormAtMu015) {
  auto rotor = test::uniformBlade(1e3, 1e3, 50.0, 1e5, 0.01, 4);
  rotor.root.type = model::RootType::FlapHinge;
  rotor.root_cutout = 0.0;
  rotor.omega_rad_s = 1.0;  // tip Mach number 0.015: incompressible
  rotor.airfoil.cd0 = rotor.airfoil.cd2 = 0.0;
  rotor.analysis.tip_loss = false;
  rotor.analysis.aerodynamics = model::Aerodynamics::QuasiSteady;
  rotor.pretwist = -0.14;
  rotor.analysis.modes = 1;  // the rigid flap mode alone: the rigid blade of the closed form
  const double mu = 0.15;

  const test::BladeSetup<inflow::UniformInflow> setup(rotor, 0.005, mu);
  const structure::BladeModel& blade = setup.blade;
  const double lambda = setup.inflow.lambda(0.5, 0.0);
  aeroelastic::OperatingPoint op;
  op.theta0 = 0.2;
  op.theta1c = 0.02;
  op.theta1s = -0.05;
  const aeroelastic::BladeResponseSystem system = setup.system(op, mu);
  aeroelastic::BladeResponseSystem mutable_system = system;
  const auto solution = response::FetSolver().solve(mutable_system);
  ASSERT_TRUE(solution.report().converged) << solution.report().reason;

  std::vector<double> beta;
  for (const auto& p : solution.sample(72)) {
    beta.push_back(blade.displacementAt(system.bladeState(p).q, 1.0).w);  // w(1) = beta * 1
  }
  const double g = rotor.lock_number, tw = rotor.pretwist, mu2 = mu * mu;
  const double beta0 =
      g * (op.theta0 * (1 + mu2) / 8 + tw * (0.1 + mu2 / 12) + mu * op.theta1s / 6 - lambda / 6);
  const double beta1c =
      (-(8.0 / 3.0) * mu * (op.theta0 - 0.75 * lambda + 0.75 * tw) - (1 + 1.5 * mu2) * op.theta1s) /
      (1 - mu2 / 2);
  const double beta1s = -(4.0 / 3.0) * mu * beta0 / (1 + mu2 / 2) + op.theta1c;
  const auto first = loads::harmonic(beta, 1);
  EXPECT_NEAR(loads::mean(beta), beta0, 0.02 * std::abs(beta0));
  EXPECT_NEAR(first.cos, beta1c, 0.02 * std::abs(beta1c));
  EXPECT_NEAR(first.sin, beta1s, 0.02 * std::abs(beta1s));
}
