// The Floquet analysis of the trimmed blade (response/floquet_stability.hpp, EvaluationOptions::
// stability; docs/validation.md item 26) on the blade itself: a stiff flap-hinged blade in hover
// damps its flap mode as rigid flapping does, and the stiff corner whose response failed without
// structural damping converges by the continuation in damping (continuation.cpp), its torsion
// mode undamped by the air.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "rotorstudio/aeroelastic/rotor_evaluation.hpp"
#include "support/test_rotors.hpp"

using namespace rotorstudio;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// The preset times 100 in EIy, EIz and GJ with a flap hinge at 0.04 R and 4 modes.
model::RotorSpec stiffHingedBlade() {
  model::RotorSpec rotor = test::baselineRotor();
  for (auto& s : rotor.sections) {
    s.EIy *= 100.0;
    s.EIz *= 100.0;
    s.GJ *= 100.0;
  }
  rotor.root.type = model::RootType::FlapHinge;
  rotor.root.offset = 0.04;
  rotor.analysis.modes = 4;
  return rotor;
}

const response::FloquetMode& modeOf(const aeroelastic::BladeStability& s, structure::ModeKind kind,
                                    double near_per_rev) {
  const response::FloquetMode* best = nullptr;
  for (const auto& m : s.floquet.modes) {
    if (s.kinds.at(static_cast<std::size_t>(m.dominant_mode)) == kind &&
        (!best || std::abs(m.frequency - near_per_rev) < std::abs(best->frequency - near_per_rev)))
      best = &m;
  }
  if (!best)
    throw std::runtime_error("no such mode");
  return *best;
}

aeroelastic::Evaluation evaluateWithStability(
    const model::RotorSpec& rotor,
    std::shared_ptr<const aeroelastic::EvaluationWarmStart> warm = nullptr) {
  aeroelastic::EvaluationOptions options;
  options.stability = true;
  options.warm_start = std::move(warm);
  return aeroelastic::evaluateRotor(rotor, options);
}

}  // namespace

// Rigid flapping about a hinge at e: I_b beta'' + C beta' + ... with I_b = m0 R^3 (1 - e)^3 / 3 and
// the lift's damping C = (rho a c Omega R^4 / 2) integral over the lifting span of x (x - e)^2 dx,
// so that the decay rate is -C / (2 I_b) = -(gamma / 16) 4 integral x (x - e)^2 dx / (1 - e)^3,
// gamma / 16 with e = 0 on the whole span (Johnson 1980, Helicopter Theory, section 9.2; Bramwell
// 1976, section 4.3). Hover, quasi-steady aerodynamics, uniform inflow, no tip loss, and a tip
// Mach number of 0.06 (a tenth of the rotor speed: gamma and the nondimensional model are
// unchanged), so that compressibility does not raise the slope. Measured: -0.32817 against
// -0.32901 (0.26 %).
TEST(BladeStability, AStiffHingedBladeDampsItsFlapModeAsRigidFlapping) {
  model::RotorSpec rotor = stiffHingedBlade();
  rotor.flight.advance_ratio = 0.0;
  rotor.flight.trim = model::TrimKind::WindTunnel;
  rotor.flight.shaft_tilt = 0.0;
  rotor.analysis.aerodynamics = model::Aerodynamics::QuasiSteady;
  rotor.analysis.inflow = model::InflowKind::Uniform;
  rotor.analysis.tip_loss = false;
  rotor.omega_rad_s /= 10.0;
  const auto e = evaluateWithStability(rotor);
  ASSERT_TRUE(e.converged) << e.failure;
  ASSERT_TRUE(e.stability);
  ASSERT_EQ(e.stability->failure, "");
  // The torsion mode has no damping from the air (docs/model.md section 5: the airloads carry no
  // pitch-rate moment) nor from the structure: neutral.
  EXPECT_EQ(e.stability->floquet.verdict(), response::StabilityVerdict::Neutral);
  const double h = rotor.root.offset, x0 = rotor.root_cutout;
  const auto primitive = [h](double x) {
    return std::pow(x, 4) / 4.0 - 2.0 * h * std::pow(x, 3) / 3.0 + h * h * x * x / 2.0;
  };
  const double expected =
      -rotor.lock_number / 16.0 * 4.0 * (primitive(1.0) - primitive(x0)) / std::pow(1.0 - h, 3);
  const auto& flap = modeOf(*e.stability, structure::ModeKind::Flap, 1.0);
  EXPECT_NEAR(flap.decay_rate, expected, 0.01 * std::abs(expected));
  EXPECT_NEAR(flap.frequency, 1.02, 0.01);  // the damped frequency below the hinged 1.07 /rev
}

// The preset times 100, flap-hinged, 4 modes, at mu 0.4 and CT/sigma 0.12 without structural
// damping (the preset's): its direct trim fails in a response solve of its 12th trim step (theta0
// 28.8 deg, a retreating-blade pitch near 51 deg); with 0.2 % modal damping it trims directly. The
// continuation in damping (0.5, 0.2, 0.1, 0.05 %, then none) reaches the undamped trim, the same
// as a continuation made by hand (0.2 % then none, warm-started). Floquet: at 0.2 % the torsion
// mode's (36.7 /rev) damping ratio is the structural 0.2 % alone, and without it none: the air
// does not damp that mode there (nor the quasi-steady or frozen-memory linearisation of the
// airloads, which has no pitch-rate moment), the reason the undamped response was fragile.
TEST(BladeStability, AResponseThatFailsConvergesByTheContinuationInDamping) {
  model::RotorSpec rotor = stiffHingedBlade();
  rotor.flight.advance_ratio = 0.4;
  rotor.flight.ct_over_sigma = 0.12;
  rotor.analysis.aero_root_segment_end = 0.4;  // the rotor file's advice: it ends at mu
  const auto e = evaluateWithStability(rotor);
  ASSERT_TRUE(e.converged) << e.failure;
  for (const double r : e.trim.residual)
    EXPECT_LT(std::abs(r), aeroelastic::EvaluationOptions{}.trim_tolerance);
  EXPECT_NEAR(e.trim.controls.theta0, 29.05 * kDeg, 0.02 * kDeg);

  model::RotorSpec damped = rotor;
  damped.analysis.structural_damping = 0.002;
  const auto d = evaluateWithStability(damped);
  ASSERT_TRUE(d.converged) << d.failure;
  aeroelastic::EvaluationOptions warm;
  warm.warm_start = d.warm_start;
  const auto by_hand = aeroelastic::evaluateRotor(rotor, warm);
  ASSERT_TRUE(by_hand.converged) << by_hand.failure;
  EXPECT_NEAR(by_hand.trim.controls.theta0, e.trim.controls.theta0, 1e-4 * kDeg);
  EXPECT_NEAR(by_hand.trim.controls.theta1s, e.trim.controls.theta1s, 1e-4 * kDeg);

  ASSERT_TRUE(d.stability && e.stability);
  EXPECT_NEAR(modeOf(*d.stability, structure::ModeKind::Torsion, 36.7).damping_ratio, 0.002, 1e-4);
  EXPECT_NEAR(modeOf(*e.stability, structure::ModeKind::Torsion, 36.7).damping_ratio, 0.0, 1e-4);
  EXPECT_EQ(e.stability->floquet.verdict(), response::StabilityVerdict::Neutral);
}
