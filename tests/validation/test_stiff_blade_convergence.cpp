// Issue 35 item 6 (docs/validation.md, "Breaking it"; docs/evaluation.md, "Axial modes"): the
// preset's sections times 10 and 100, an articulated blade and a near-rigid hinged blade converge
// from rest, and the hover trim of a stiff blade does not depend on the modes kept. With the
// sections times 10 the blade's axial mode (31.4 /rev) is its 7th; in the response basis it was
// a nearly null direction of the modal equations (the axial condensation cancels its axial
// part), and these evaluations stalled from rest ("did not converge at the start") or trimmed
// the precone-0.5 hover case to theta0 = 59.4 deg.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "rotorstudio/aeroelastic/rotor_evaluation.hpp"
#include "rotorstudio/structure/blade_model.hpp"
#include "rotorstudio/structure/modes.hpp"
#include "support/test_rotors.hpp"

using namespace rotorstudio;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// The preset with EIy, EIz and GJ times `factor`.
model::RotorSpec stiffened(double factor) {
  model::RotorSpec rotor = test::baselineRotor();
  for (auto& s : rotor.sections) {
    s.EIy *= factor;
    s.EIz *= factor;
    s.GJ *= factor;
  }
  return rotor;
}

// Issue 35's hover case: precone 0.5 deg, advance ratio 0, wind-tunnel trim at shaft tilt 0.
model::RotorSpec stiffHover(double factor, double precone_deg, int modes) {
  model::RotorSpec rotor = stiffened(factor);
  rotor.precone = precone_deg * kDeg;
  rotor.flight.advance_ratio = 0.0;
  rotor.flight.trim = model::TrimKind::WindTunnel;
  rotor.flight.shaft_tilt = 0.0;
  rotor.analysis.modes = modes;
  return rotor;
}

double trimmedTheta0(const model::RotorSpec& rotor) {
  const auto e = aeroelastic::evaluateRotor(rotor);
  EXPECT_TRUE(e.converged) << e.failure;
  return e.trim.controls.theta0;
}

}  // namespace

// The response basis keeps the first modes that are not axial, in order; the full list (the
// fan plot's) still has the axial mode.
TEST(StiffBlades, TheResponseBasisLeavesOutAxialModes) {
  const structure::BladeModel blade(stiffened(10.0));
  const auto all = structure::computeModes(blade, 10);
  const auto response =
      structure::computeModes(blade, 9, 1.0, structure::ModeSelection::WithoutAxial);
  ASSERT_EQ(all.modes.size(), 10u);
  ASSERT_EQ(response.modes.size(), 9u);
  std::size_t kept = 0;
  for (const auto& m : all.modes) {
    if (m.kind == structure::ModeKind::Axial) {
      EXPECT_NEAR(m.frequency, 31.4, 0.1);
      continue;
    }
    ASSERT_LT(kept, response.modes.size());
    EXPECT_EQ(response.modes[kept].frequency, m.frequency);
    ++kept;
  }
  EXPECT_EQ(kept, 9u);
  for (const auto& m : response.modes)
    EXPECT_NE(m.kind, structure::ModeKind::Axial);
}

// Before: "the periodic response did not converge at the start" for every one of these.
TEST(StiffBlades, ConvergeFromRest) {
  for (const double factor : {10.0, 100.0})
    EXPECT_TRUE(aeroelastic::evaluateRotor(stiffened(factor)).converged) << factor;
  model::RotorSpec articulated = stiffened(100.0);
  articulated.root.type = model::RootType::FlapLagHinge;
  articulated.root.offset = 0.04;
  const auto a = aeroelastic::evaluateRotor(articulated);
  EXPECT_TRUE(a.converged) << a.failure;
  // Near-rigid, flap-hinged: converged with 4 modes before, not with 9; now the same trim.
  model::RotorSpec rigid = test::baselineRotor();
  for (auto& s : rigid.sections)
    s.EIy = s.EIz = s.GJ = 1.0;
  rigid.root.type = model::RootType::FlapHinge;
  rigid.analysis.modes = 9;
  const double nine = trimmedTheta0(rigid);
  rigid.analysis.modes = 4;
  EXPECT_NEAR(nine, trimmedTheta0(rigid), 0.02 * kDeg);
}

// Before: theta0 59.4 deg at 9 modes, 13.9 deg at 6 (with the axial mode as the 6th), 86 deg
// unconverged at times 50. Now 13.76 deg at 6, 9 and 12 modes, 0.01 deg from precone 2.5's.
TEST(StiffBlades, PreconeHoverTrimDoesNotDependOnTheModesKept) {
  const double nine = trimmedTheta0(stiffHover(30.0, 0.5, 9));
  EXPECT_NEAR(nine, 13.76 * kDeg, 0.05 * kDeg);
  for (const int modes : {6, 12})
    EXPECT_NEAR(trimmedTheta0(stiffHover(30.0, 0.5, modes)), nine, 0.01 * kDeg) << modes;
  EXPECT_NEAR(trimmedTheta0(stiffHover(30.0, 2.5, 9)), nine, 0.05 * kDeg);
  EXPECT_NEAR(trimmedTheta0(stiffHover(50.0, 0.5, 9)), nine, 0.05 * kDeg);
}

namespace {

// Issue 35 item 6's open corner (docs/validation.md, the sweep): the preset times 100,
// cantilevered, at mu 0.4 and CT/sigma 0.12.
model::RotorSpec stiffCorner(int modes) {
  model::RotorSpec rotor = stiffened(100.0);
  rotor.analysis.modes = modes;
  rotor.flight.advance_ratio = 0.4;
  rotor.flight.ct_over_sigma = 0.12;
  rotor.analysis.aero_root_segment_end = 0.4;  // the rotor file's advice: it ends at mu
  return rotor;
}

}  // namespace

// Its trim from the rigid-blade start cycles at a fold of the trimmed thrust (theta0 18-21 deg,
// the vertical force 7-14 % of the weight short, the trim Jacobian's smallest singular value
// 0.06); before the continuation in stiffness it failed there. From a tenth of its stiffness
// the continuation trims it at theta0 29.8 deg, theta1s -24.0 deg, with 4 modes as with 12.
TEST(StiffBlades, ATrimThatFoldsConvergesByTheContinuationInStiffness) {
  const auto four = aeroelastic::evaluateRotor(stiffCorner(4));
  ASSERT_TRUE(four.converged) << four.failure;
  // The direct trim's iterations, all of them spent, are counted with the stages'.
  EXPECT_GT(four.trim_iterations, aeroelastic::EvaluationOptions{}.max_trim_iterations);
  for (const double r : four.trim.residual)
    EXPECT_LT(std::abs(r), aeroelastic::EvaluationOptions{}.trim_tolerance);
  EXPECT_NEAR(four.trim.controls.theta0, 29.78 * kDeg, 0.05 * kDeg);
  const auto twelve = aeroelastic::evaluateRotor(stiffCorner(12));
  ASSERT_TRUE(twelve.converged) << twelve.failure;
  EXPECT_NEAR(twelve.trim.controls.theta0, four.trim.controls.theta0, 0.05 * kDeg);
  EXPECT_NEAR(twelve.trim.controls.theta1s, four.trim.controls.theta1s, 0.05 * kDeg);
}

// The continuation spends the evaluation's budget: with 300 response iterations (the direct
// trim takes 236) it ends over budget, naming the evaluation's cap and the direct trim's failure.
TEST(StiffBlades, TheContinuationSpendsTheEvaluationsBudget) {
  aeroelastic::EvaluationOptions options;
  options.budget.response_iterations = 300;
  const auto e = aeroelastic::evaluateRotor(stiffCorner(4), options);
  EXPECT_FALSE(e.converged);
  EXPECT_TRUE(e.over_budget);
  EXPECT_NE(e.failure.find("the evaluation's budget of 300 response iterations is spent, in the "
                           "continuation in stiffness after: the trim did not converge"),
            std::string::npos)
      << e.failure;
  EXPECT_LE(e.response_iterations, 301);
}
