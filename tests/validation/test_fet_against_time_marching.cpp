// docs/validation.md item 16: the finite-element-in-time solution of the blade's modal equations
// equals a time-marching integration of the same equations run to periodic steady state: tip
// responses within 1e-4 of their peak and 4/rev hub loads within 1 %. Fixed controls near the
// baseline trim (quasi-steady aerodynamics, linear inflow, mu = 0.3). The lag mode of the
// baseline has almost no damping, so a transient would take hundreds of revolutions to die
// out; both solvers therefore see the same equations with 5 % modal structural damping.
#include <gtest/gtest.h>

#include <cmath>

#include "rotorstudio/aeroelastic/blade_airloads.hpp"
#include "rotorstudio/aeroelastic/blade_response_system.hpp"
#include "rotorstudio/inflow/drees_inflow.hpp"
#include "rotorstudio/loads/fixed_frame.hpp"
#include "rotorstudio/loads/vibratory_loads.hpp"
#include "rotorstudio/response/fet_solver.hpp"
#include "rotorstudio/response/time_marching.hpp"
#include "support/blade_setup.hpp"
#include "support/test_rotors.hpp"

using namespace rotorstudio;

namespace {

std::vector<double> tipFlap(const structure::BladeModel& blade,
                            const aeroelastic::BladeResponseSystem& system,
                            const std::vector<response::ModalPoint>& points, int which) {
  std::vector<double> out;
  for (const auto& p : points) {
    const auto d = blade.displacementAt(system.bladeState(p).q, 1.0);
    out.push_back(which == 0 ? d.w : which == 1 ? d.v : d.phi);
  }
  return out;
}

double peak(const std::vector<double>& x) {
  double m = 0.0;
  for (double v : x)
    m = std::max(m, std::abs(v));
  return m;
}

}  // namespace

TEST(FetAgainstTimeMarching, TipResponseAndVibratoryHubLoadsAgree) {
  auto rotor = test::baselineRotor();
  rotor.analysis.structural_damping = 0.05;
  // Time marching has no periodic trajectory for the unsteady memory (ModalSystem contract).
  rotor.analysis.aerodynamics = model::Aerodynamics::QuasiSteady;
  const double mu = rotor.flight.advance_ratio;
  const test::BladeSetup<inflow::DreesInflow> setup(rotor, 0.0049, mu, 0.098);
  const structure::BladeModel& blade = setup.blade;
  aeroelastic::OperatingPoint op;
  op.theta0 = 0.253;
  op.theta1c = 0.022;
  op.theta1s = -0.084;
  op.shaft_tilt = 0.098;
  aeroelastic::BladeResponseSystem system = setup.system(op, mu);

  // The preset's 12 time elements. At 8 the tip torsion differed from the march by 2.1e-4 of its
  // peak (flap, lag and the 4/rev loads passed).
  response::FetOptions fet_options;
  fet_options.elements = rotor.analysis.time_elements;
  const auto fet = response::FetSolver(fet_options).solve(system);
  ASSERT_TRUE(fet.report().converged) << fet.report().reason;
  response::TimeMarchingOptions tm_options;
  tm_options.steps_per_revolution = 1440;  // Newmark phase error (k dpsi)^2/12 near 4e-5 at 4/rev
  tm_options.tolerance = 1e-6;
  // The condensed axial rates come from central differences (noise near 1e-10 relative), so the
  // per-step Newton tolerance sits above that floor.
  tm_options.step_tolerance = 1e-9;
  const auto start = fet.at(0.0);
  const auto marched = response::TimeMarchingSolver(tm_options).solve(system, start.p, start.pd);
  ASSERT_TRUE(marched.report().converged) << marched.report().reason;

  const int n = rotor.analysis.azimuth_steps;
  const auto a_points = fet.sample(n), b_points = marched.sample(n);
  for (int which = 0; which < 3; ++which) {
    const auto a = tipFlap(blade, system, a_points, which);
    const auto b = tipFlap(blade, system, b_points, which);
    double worst = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i)
      worst = std::max(worst, std::abs(a[i] - b[i]));
    EXPECT_LT(worst, 1e-4 * peak(a)) << (which == 0 ? "flap" : which == 1 ? "lag" : "torsion");
  }
  const auto hub = [&](const std::vector<response::ModalPoint>& points) {
    std::vector<loads::LoadVector> rotating;
    for (auto p : points) {
      for (int pass = 0; pass < 3; ++pass)
        p.pdd -= system.residual(p, false).r;  // M = I
      rotating.push_back(system.rootLoads(p));
    }
    return loads::vibratoryLoads(loads::fixedFrameLoads(rotating, rotor.blades), rotor.blades);
  };
  const auto va = hub(a_points), vb = hub(b_points);
  for (std::size_t c = 0; c < 6; ++c) {
    EXPECT_NEAR(va.amplitude[c], vb.amplitude[c], 0.01 * va.amplitude[c]) << loads::kLoadNames[c];
  }
}
