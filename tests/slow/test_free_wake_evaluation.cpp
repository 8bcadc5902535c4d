// The free-wake baseline (docs/validation.md item 13 at the rotor level): the full evaluation
// at mu = 0.3 trims with the wake coupled, the wake converges, its inflow has the sign of Drees's
// longitudinal gradient, and its 4/rev hub loads differ from those with linear inflow (the
// figures of both are printed for the record; docs/free_wake.md discusses them). Label `slow`.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "rotorstudio/aeroelastic/rotor_evaluation.hpp"
#include "rotorstudio/model/design_vector.hpp"
#include "rotorstudio/numerics/thread_pool.hpp"
#include "support/regression_baseline.hpp"
#include "support/test_rotors.hpp"

using namespace rotorstudio;

namespace {

// The preset rotor at design x, with the free-wake inflow.
model::RotorSpec freeWakeRotor(const model::DesignVector& x) {
  auto rotor = model::applyDesign(test::baselineRotor(), x, "test");
  rotor.analysis.inflow = model::InflowKind::FreeWake;
  return rotor;
}

// The preset with the free wake, changed by edit(rotor, value), evaluated for each of two values.
template <class Value, class Edit>
std::array<aeroelastic::Evaluation, 2> evaluateEach(const std::array<Value, 2>& values, Edit edit) {
  std::array<aeroelastic::Evaluation, 2> e;
  for (std::size_t i = 0; i < 2; ++i) {
    auto rotor = test::baselineRotor();
    rotor.analysis.inflow = model::InflowKind::FreeWake;
    edit(rotor, values[i]);
    e[i] = aeroelastic::evaluateRotor(rotor);
  }
  return e;
}

}  // namespace

TEST(FreeWakeEvaluation, BaselineTrimsWithTheWakeCoupled) {
  auto rotor = test::baselineRotor();
  const aeroelastic::Evaluation linear = aeroelastic::evaluateRotor(rotor);
  rotor.analysis.inflow = model::InflowKind::FreeWake;
  const aeroelastic::Evaluation wake = aeroelastic::evaluateRotor(rotor);
  ASSERT_TRUE(linear.converged) << linear.failure;
  ASSERT_TRUE(wake.converged) << wake.failure;
  EXPECT_TRUE(wake.wake.used);
  EXPECT_GE(wake.wake.couplings, 2);
  EXPECT_LT(wake.wake.inflow_change, 2e-3);
  EXPECT_LT(wake.wake.rms_change, rotor.analysis.free_wake.tolerance);
  for (const double r : wake.trim.residual)
    EXPECT_LT(std::abs(r), 1e-8);
  EXPECT_GT(wake.trim.controls.shaft_tilt, 0.0);  // forward, as with linear inflow
  EXPECT_LT(wake.trim.controls.theta1s, 0.0);
  EXPECT_EQ(wake.inflow.model, "free_wake");
  EXPECT_GT(wake.inflow.kx, 0.0);  // more inflow aft, as Drees
  EXPECT_GT(wake.inflow.lambda0, 0.0);
  double largest_difference = 0.0;
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_TRUE(std::isfinite(wake.vibratory.normalized[i]));
    EXPECT_GT(wake.vibratory.normalized[i], 0.0);
    largest_difference =
        std::max(largest_difference,
                 std::abs(wake.vibratory.normalized[i] / linear.vibratory.normalized[i] - 1.0));
  }
  EXPECT_GT(largest_difference, 0.05);
  std::printf("4/rev normalised [Fx Fy Fz Mx My Mz]\n linear:");
  for (const double f : linear.vibratory.normalized)
    std::printf(" %.5f", f);
  std::printf("\n free wake:");
  for (const double f : wake.vibratory.normalized)
    std::printf(" %.5f", f);
  std::printf(
      "\n inflow linear lambda0 %.5f kx %.3f ky %.3f; free wake lambda0 %.5f kx %.3f "
      "ky %.3f; %d couplings, %.0f ms\n",
      linear.inflow.lambda0, linear.inflow.kx, linear.inflow.ky, wake.inflow.lambda0,
      wake.inflow.kx, wake.inflow.ky, wake.wake.couplings, wake.wall_ms);
  // The regression baseline (support/regression_baseline.hpp) of the free-wake case.
  test::expectRegressionBaseline("baseline_free_wake",
                                 test::regressionFigures(wake, test::rotatingFrequencies(rotor)));
}

// docs/validation.md, item 13 (Munk's bound): at the mu = 0.3 baseline the induced power is at
// least Munk's/Glauert's minimum CT^2 / (2 sqrt(mu^2 + lambda^2)) for a lifting system of span 2R
// (factor >= 1; 1.05-1.5 expected of a four-bladed rotor), and the time-mean induced inflow over
// the disk between the blades, the wake's mass flux, is momentum theory's within 10 %. Engine
// 0.3.9, which left each blade's own trailed near wake out of its own inflow, gave 0.34.
TEST(FreeWakeEvaluation, InducedPowerMeetsTheMomentumMinimum) {
  auto rotor = test::baselineRotor();
  rotor.analysis.inflow = model::InflowKind::FreeWake;
  const aeroelastic::Evaluation e = aeroelastic::evaluateRotor(rotor);
  ASSERT_TRUE(e.converged) << e.failure;
  std::printf("induced power factor %.4f, disk mean lambda_i %.5f, momentum %.5f (ratio %.3f)\n",
              e.performance.induced_power_factor, e.wake.disk_mean_lambda_i,
              e.wake.momentum_lambda_i, e.wake.disk_mean_lambda_i / e.wake.momentum_lambda_i);
  EXPECT_GE(e.performance.induced_power_factor, 1.0);
  EXPECT_LE(e.performance.induced_power_factor, 1.5);
  ASSERT_GT(e.wake.momentum_lambda_i, 0.0);
  EXPECT_NEAR(e.wake.disk_mean_lambda_i / e.wake.momentum_lambda_i, 1.0, 0.10);
}

// The near wake's own lifting line makes the result independent of the airload stations: 15 and
// 36 outer stations give the induced power factor and the collective within 2 % (the issue's
// lifting-line criterion; at engine 0.3.9 the Gauss stations' trailers, 0.002 R apart at the
// ends of their segments, did not converge).
TEST(FreeWakeEvaluation, TheStationCountChangesTheInducedPowerLittle) {
  const std::array<int, 2> counts = {15, 36};
  const auto e = evaluateEach(
      counts, [](model::RotorSpec& rotor, int n) { rotor.analysis.free_wake.aero_stations = n; });
  for (std::size_t i = 0; i < 2; ++i) {
    ASSERT_TRUE(e[i].converged) << counts[i] << ": " << e[i].failure;
    std::printf("%d outer stations: induced power factor %.4f, theta0 %.4f deg\n", counts[i],
                e[i].performance.induced_power_factor,
                e[i].trim.controls.theta0 * 180.0 / std::numbers::pi);
  }
  EXPECT_NEAR(e[0].performance.induced_power_factor, e[1].performance.induced_power_factor,
              0.02 * e[1].performance.induced_power_factor);
  EXPECT_NEAR(e[0].trim.controls.theta0, e[1].trim.controls.theta0,
              0.02 * e[1].trim.controls.theta0);
}

// Three free turns suffice at mu = 0.3 (docs/validation.md, item 14): closing the wake with the
// far-wake cylinders changes the baseline's induced power factor by 0.06 % and no 4/rev load by
// more than 0.1 % (they start some 5.7 R downstream).
TEST(FreeWakeEvaluation, AtMuPointThreeTheFarWakeChangesLittle) {
  const auto e = evaluateEach(
      std::array{model::FarWake::None, model::FarWake::Cylinder},
      [](model::RotorSpec& rotor, model::FarWake far) { rotor.analysis.free_wake.far_wake = far; });
  for (const aeroelastic::Evaluation& each : e)
    ASSERT_TRUE(each.converged) << each.failure;
  EXPECT_NEAR(e[1].performance.induced_power_factor, e[0].performance.induced_power_factor,
              5e-3 * e[0].performance.induced_power_factor);
  for (std::size_t c = 0; c < 6; ++c) {
    EXPECT_NEAR(e[1].vibratory.normalized[c], e[0].vibratory.normalized[c],
                5e-3 * e[0].vibratory.normalized[c])
        << c;
  }
  std::printf("mu = 0.3: induced power factor %.5f without, %.5f with the far-wake cylinders\n",
              e[0].performance.induced_power_factor, e[1].performance.induced_power_factor);
}

// Hover runs through the evaluation (the preset at mu = 0, wind-tunnel trim, no shaft tilt): the
// coupled free wake converges, with every blade's near wake resolving the tip loss. Its induced
// power factor and mean inflow are printed; docs/free_wake.md compares them with item 12's bands
// (not yet met: a finding).
TEST(FreeWakeEvaluation, HoverConvergesThroughTheEvaluation) {
  auto rotor = test::baselineRotor();
  rotor.analysis.inflow = model::InflowKind::FreeWake;
  rotor.flight.advance_ratio = 0.0;
  rotor.flight.trim = model::TrimKind::WindTunnel;
  rotor.flight.shaft_tilt = 0.0;
  const aeroelastic::Evaluation e = aeroelastic::evaluateRotor(rotor);
  ASSERT_TRUE(e.converged) << e.failure;
  EXPECT_LT(e.wake.inflow_change, 2e-3);
  EXPECT_NEAR(e.trim.ct, e.performance.ct, 1e-12);
  const double ideal = std::sqrt(e.performance.ct / 2.0);
  std::printf(
      "hover: CT %.6f, kappa %.4f, mean lambda_i / sqrt(CT/2) %.4f, disk mean %.4f, "
      "theta0 %.3f deg, %d couplings\n",
      e.performance.ct, e.performance.induced_power_factor, e.inflow.mean_lambda_i / ideal,
      e.wake.disk_mean_lambda_i / ideal, e.trim.controls.theta0 * 180.0 / std::numbers::pi,
      e.wake.couplings);
  EXPECT_GT(e.performance.induced_power_factor, 0.5);
  EXPECT_GT(e.inflow.mean_lambda_i, 0.0);
}

// Item 12's half step through the evaluation: the preset in hover flown at fixed controls (the
// collective the wind-tunnel trim finds, 13.907 deg at the root) with the free wake closed by the
// far-wake cylinders, at d psi = 10 and 5 deg (15 outer stations, for time): CT changes by less
// than 2 % (0.0048989 and 0.0049223 with the preset's 30 stations, +0.48 %). Without the far wake
// this coupling did not converge at fixed controls (RMS change 5e-3 R after 100 iterations).
TEST(FreeWakeEvaluation, HoverHalfStepAtFixedCollectiveChangesThrustLittleItem12) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  const std::array<double, 2> steps_deg = {10.0, 5.0};
  const auto e = evaluateEach(steps_deg, [](model::RotorSpec& rotor, double step_deg) {
    rotor.analysis.free_wake.aero_stations = 15;
    rotor.analysis.free_wake.dpsi = step_deg * kDeg;
    rotor.flight.advance_ratio = 0.0;
    rotor.flight.shaft_tilt = 0.0;
    rotor.flight.trim = model::TrimKind::None;
    rotor.flight.controls = {13.907 * kDeg, 0.0, 0.0};
  });
  for (std::size_t i = 0; i < 2; ++i)
    ASSERT_TRUE(e[i].converged) << steps_deg[i] << " deg: " << e[i].failure;
  std::printf("hover at fixed collective: CT %.7f (10 deg), %.7f (5 deg)\n", e[0].performance.ct,
              e[1].performance.ct);
  EXPECT_GT(e[0].performance.ct, 0.004);
  EXPECT_NEAR(e[1].performance.ct / e[0].performance.ct, 1.0, 0.02);
}

TEST(FreeWakeEvaluation, CaseTwoOptimumConvergesWithTheWake) {
  // The design the case-II run (min-max, linear inflow) found; the paper's Fig. 3 evaluates such
  // a design with the free wake. With the blades in the shaft plane and the own tip vortex kept
  // from age 0, the coupling oscillated here by 9-64 % between couplings (docs/free_wake.md).
  const aeroelastic::Evaluation e =
      aeroelastic::evaluateRotor(freeWakeRotor({0.00825, 0.0305, 0.004305, 1.012}));
  ASSERT_TRUE(e.converged) << e.failure;
  EXPECT_LT(e.wake.inflow_change, 2e-3);
  EXPECT_LE(e.wake.couplings, 8);
}

// The second attempt of the trim-wake coupling, from the same trim with the circulation
// under-relaxed, converges where the plain one stops, and to the result of the plain one within
// the coupling's tolerance. Up to engine 0.3.5 two corners of the paper's design space, (EIy, EIz,
// GJ, m) = (0.00756, 0.03484, 0.007995, 1.2) and (0.01404, 0.03484, 0.004305, 0.8), ended the
// plain coupling in a cycle (a close vortex passage at x = 0.53, psi = 90 deg jumping between two
// states, docs/free_wake.md); with the root segment of stations ending at mu (engine 0.3.6) all 16
// corners converge in 5-9 plain couplings, so the plain attempt is cut to 3 here.
TEST(FreeWakeEvaluation, TheRelaxedCouplingConvergesWhereThePlainOneStops) {
  const auto rotor = freeWakeRotor({0.00756, 0.03484, 0.007995, 1.2});
  const aeroelastic::Evaluation plain = aeroelastic::evaluateRotor(rotor);
  ASSERT_TRUE(plain.converged) << plain.failure;
  ASSERT_GT(plain.wake.couplings, 3);
  aeroelastic::EvaluationOptions options;
  options.plain_wake_couplings = 3;
  const aeroelastic::Evaluation e = aeroelastic::evaluateRotor(rotor, options);
  ASSERT_TRUE(e.converged) << e.failure;
  EXPECT_GT(e.wake.couplings, 3);  // the plain attempt's 3, then the relaxed ones
  EXPECT_LT(e.wake.inflow_change, 2e-3);
  for (const double r : e.trim.residual)
    EXPECT_LT(std::abs(r), 1e-8);
  for (std::size_t c = 0; c < 6; ++c) {
    EXPECT_NEAR(e.vibratory.normalized[c], plain.vibratory.normalized[c],
                0.01 * plain.vibratory.normalized[c])
        << c;
  }
}

// An optimizer's candidate near the baseline, warm-started from the baseline's free-wake
// evaluation (its trim, response and wake: EvaluationWarmStart::wake), reaches the cold
// evaluation's state within the coupling's tolerance in fewer couplings. The 4/rev loads of the
// 16 corners of the paper's bounds agreed within 1.9e-3 this way, except at one corner where
// nearby designs take one of two coupled states (docs/free_wake.md, "Warm start").
TEST(FreeWakeEvaluation, ANearbyDesignResumesTheBaselinesWake) {
  const model::DesignVector baseline = model::baselineDesign(test::baselineRotor());
  const aeroelastic::Evaluation base = aeroelastic::evaluateRotor(freeWakeRotor(baseline));
  ASSERT_TRUE(base.converged && base.warm_start) << base.failure;
  ASSERT_TRUE(base.warm_start->wake && base.warm_start->circulation);
  model::DesignVector x = baseline;
  x.EIz *= 1.05;
  const auto rotor = freeWakeRotor(x);
  const aeroelastic::Evaluation cold = aeroelastic::evaluateRotor(rotor);
  aeroelastic::EvaluationOptions options;
  options.warm_start = base.warm_start;
  const aeroelastic::Evaluation warm = aeroelastic::evaluateRotor(rotor, options);
  ASSERT_TRUE(cold.converged && warm.converged) << cold.failure << warm.failure;
  EXPECT_LT(warm.wake.couplings, cold.wake.couplings);
  EXPECT_LT(warm.wake.inflow_change, 2e-3);
  EXPECT_LT(warm.wake.rms_change, rotor.analysis.free_wake.tolerance);
  for (const double r : warm.trim.residual)
    EXPECT_LT(std::abs(r), 1e-8);
  for (std::size_t c = 0; c < 6; ++c) {
    EXPECT_NEAR(warm.vibratory.normalized[c], cold.vibratory.normalized[c],
                2e-3 * cold.vibratory.normalized[c])
        << c;
  }
  // A linear-inflow warm start carries no wake: the free wake then starts cold.
  auto linear_rotor = test::baselineRotor();
  const aeroelastic::Evaluation linear = aeroelastic::evaluateRotor(linear_rotor);
  ASSERT_TRUE(linear.converged && linear.warm_start);
  EXPECT_FALSE(linear.warm_start->wake);
  options.warm_start = linear.warm_start;
  const aeroelastic::Evaluation from_linear = aeroelastic::evaluateRotor(rotor, options);
  ASSERT_TRUE(from_linear.converged) << from_linear.failure;
  EXPECT_GT(from_linear.wake.couplings, warm.wake.couplings);
}

TEST(FreeWakeEvaluation, TwoThreadsGiveTheSameEvaluation) {
  auto rotor = test::baselineRotor();
  rotor.analysis.inflow = model::InflowKind::FreeWake;
  numerics::ThreadPool pool(2);
  aeroelastic::EvaluationOptions options;
  options.pool = &pool;
  const aeroelastic::Evaluation one = aeroelastic::evaluateRotor(rotor);
  const aeroelastic::Evaluation two = aeroelastic::evaluateRotor(rotor, options);
  ASSERT_TRUE(one.converged) << one.failure;
  ASSERT_TRUE(two.converged) << two.failure;
  EXPECT_EQ(one.vibratory.normalized, two.vibratory.normalized);
  EXPECT_EQ(one.wake.couplings, two.wake.couplings);
}

TEST(FreeWakeEvaluation, ADivergingResponseIsAFailedEvaluationNotAnException) {
  // A light blade (mass 0.84) that a quick case-III run met: the periodic response diverged to a
  // non-finite state, which used to escape as an exception and end the whole GA run. Since the
  // FET Jacobian has the axial rates' Coriolis terms (engine 0.3.8) the response converges there
  // and the evaluation fails in the wake instead (its relaxation at an RMS change of 0.012 R
  // after 100 iterations); a better solver may trim it. A failure names the part that failed.
  const auto rotor = freeWakeRotor(
      {0.011008056437617026, 0.03387540914675054, 0.005954767708760834, 0.8440694623454227});
  aeroelastic::Evaluation e;
  ASSERT_NO_THROW(e = aeroelastic::evaluateRotor(rotor));
  if (!e.converged) {
    EXPECT_TRUE(e.failure.find("periodic response") != std::string::npos ||
                e.failure.find("free wake") != std::string::npos)
        << e.failure;
  }
  for (const double f : e.vibratory.normalized)
    EXPECT_FALSE(std::isnan(f));
}

// Fixed controls (flight.trim "none", flight.controls), as rotor test data are given: flying the
// controls a wind-tunnel trim found reproduces its thrust, flapping and 4/rev loads, without a
// trim iteration.
TEST(FixedControls, FlyingTheTrimmedControlsReproducesTheTrimmedState) {
  auto rotor = test::baselineRotor();
  rotor.flight.trim = model::TrimKind::WindTunnel;
  rotor.flight.shaft_tilt = 5.0 * std::numbers::pi / 180.0;
  const aeroelastic::Evaluation trimmed = aeroelastic::evaluateRotor(rotor);
  ASSERT_TRUE(trimmed.converged) << trimmed.failure;
  rotor.flight.trim = model::TrimKind::None;
  rotor.flight.controls = {trimmed.trim.controls.theta0, trimmed.trim.controls.theta1c,
                           trimmed.trim.controls.theta1s};
  const aeroelastic::Evaluation fixed = aeroelastic::evaluateRotor(rotor);
  ASSERT_TRUE(fixed.converged) << fixed.failure;
  EXPECT_EQ(fixed.trim_iterations, 0);
  EXPECT_DOUBLE_EQ(fixed.trim.controls.theta0, trimmed.trim.controls.theta0);
  EXPECT_NEAR(fixed.trim.ct, trimmed.trim.ct, 1e-6 * trimmed.trim.ct);
  EXPECT_NEAR(fixed.trim.beta1c, trimmed.trim.beta1c, 1e-6);
  EXPECT_NEAR(fixed.trim.beta1s, trimmed.trim.beta1s, 1e-6);
  for (std::size_t c = 0; c < 6; ++c) {
    EXPECT_NEAR(fixed.vibratory.normalized[c], trimmed.vibratory.normalized[c],
                1e-5 * trimmed.vibratory.normalized[c])
        << c;
  }
  // More collective, more thrust: the controls are flown, not trimmed away.
  rotor.flight.controls.theta0 += 1.0 * std::numbers::pi / 180.0;
  const aeroelastic::Evaluation more = aeroelastic::evaluateRotor(rotor);
  ASSERT_TRUE(more.converged) << more.failure;
  EXPECT_GT(more.trim.ct, 1.05 * trimmed.trim.ct);
}

// A case-III candidate whose coupling cycled while the near-wake trailers reached down to the
// root cut-out (inflow change 22 % after 10 plain and 20 relaxed couplings): with trailers where
// rho - mu >= 0.1 it converges in the plain coupling.
TEST(FreeWakeEvaluation, ACandidateThatCycledWithRootTrailersConverges) {
  const auto e = aeroelastic::evaluateRotor(freeWakeRotor(
      model::DesignVector::fromArray({0.01201206324, 0.01945398625, 0.00469400968, 1.074038172})));
  ASSERT_TRUE(e.converged) << e.failure;
  EXPECT_LE(e.wake.couplings, 10);
  EXPECT_LT(e.wake.inflow_change, 2e-3);
  EXPECT_GE(e.performance.induced_power_factor, 1.0);
}
