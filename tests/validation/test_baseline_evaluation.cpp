// docs/validation.md items 15 and 17 on the full baseline evaluation (quasi-steady aerodynamics,
// linear inflow, propulsive trim at mu = 0.3): the fixed-frame hub loads hold harmonics p Nb only,
// the trim residuals vanish, and the propulsive trim tilts the shaft and the cyclic forward.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>

#include "rotorstudio/aeroelastic/rotor_evaluation.hpp"
#include "rotorstudio/loads/harmonics.hpp"
#include "rotorstudio/model/design_vector.hpp"
#include "rotorstudio/response/fet_options.hpp"
#include "support/test_rotors.hpp"

using namespace rotorstudio;

TEST(BaselineEvaluation, TrimsPropulsivelyAndFiltersToBladeHarmonics) {
  auto rotor = test::baselineRotor();
  rotor.analysis.aerodynamics = model::Aerodynamics::QuasiSteady;
  const auto e = aeroelastic::evaluateRotor(rotor);
  ASSERT_TRUE(e.converged) << e.failure;

  // Item 17: residuals of the trim equations (over the weight, and in model units) below 1e-8.
  for (const double r : e.trim.residual) {
    EXPECT_LT(std::abs(r), 1e-8);
  }
  EXPECT_GT(e.trim.controls.shaft_tilt, 0.0);  // forward shaft tilt
  EXPECT_LT(e.trim.controls.theta1s, 0.0);     // forward cyclic
  EXPECT_NEAR(e.trim.ct / rotor.solidity, rotor.flight.ct_over_sigma,
              0.01 * rotor.flight.ct_over_sigma);

  // Item 15: only harmonics p Nb survive in the fixed frame (others below 1e-6 of the Nb/rev).
  const int n = static_cast<int>(e.hub_loads.size());
  for (std::size_t c = 0; c < 6; ++c) {
    const auto signal = loads::component(e.hub_loads, c);
    const double vibratory = loads::harmonic(signal, rotor.blades).amplitude();
    ASSERT_GT(vibratory, 0.0) << loads::kLoadNames[c];
    for (int h = 1; 2 * h < n; ++h) {
      if (h % rotor.blades == 0)
        continue;
      EXPECT_LT(loads::harmonic(signal, h).amplitude(), 1e-6 * vibratory)
          << loads::kLoadNames[c] << " harmonic " << h;
    }
    EXPECT_TRUE(std::isfinite(e.vibratory.normalized[c]));
  }
  // The rotor absorbs power and the induced power is at least the momentum-theory ideal.
  EXPECT_GT(e.performance.cp, 0.0);
  EXPECT_GT(e.performance.induced_power_factor, 0.95);
}

// The seed's model: Leishman-Beddoes unsteady aerodynamics with the memory marched periodically
// along the FET trajectory. It trims as tightly, and changes the 4/rev loads by tens of percent,
// not by factors, against quasi-steady strip theory.
TEST(BaselineEvaluation, UnsteadyAerodynamicsTrimsAndStaysNearQuasiSteady) {
  auto rotor = test::baselineRotor();
  ASSERT_EQ(rotor.analysis.aerodynamics, model::Aerodynamics::Unsteady);
  const auto unsteady = aeroelastic::evaluateRotor(rotor);
  ASSERT_TRUE(unsteady.converged) << unsteady.failure;
  for (const double r : unsteady.trim.residual)
    EXPECT_LT(std::abs(r), 1e-8);
  rotor.analysis.aerodynamics = model::Aerodynamics::QuasiSteady;
  const auto steady = aeroelastic::evaluateRotor(rotor);
  ASSERT_TRUE(steady.converged) << steady.failure;
  EXPECT_NEAR(unsteady.trim.controls.theta0, steady.trim.controls.theta0, 0.01);
  for (std::size_t c = 0; c < 6; ++c) {
    const double ratio = unsteady.vibratory.normalized[c] / steady.vibratory.normalized[c];
    EXPECT_GT(ratio, 0.5) << loads::kLoadNames[c];
    EXPECT_LT(ratio, 2.0) << loads::kLoadNames[c];
  }
}

namespace {

// Two evaluations of one design reach the same trim: the collective within theta0_tolerance
// (rad) and each normalised 4/rev load within load_tolerance of b's, relatively.
void expectSameTrim(const aeroelastic::Evaluation& a, const aeroelastic::Evaluation& b,
                    double theta0_tolerance, double load_tolerance) {
  EXPECT_NEAR(a.trim.controls.theta0, b.trim.controls.theta0, theta0_tolerance);
  for (std::size_t c = 0; c < 6; ++c) {
    EXPECT_NEAR(a.vibratory.normalized[c], b.vibratory.normalized[c],
                load_tolerance * b.vibratory.normalized[c])
        << loads::kLoadNames[c];
  }
}

}  // namespace

// A nearby design warm-started from the baseline's evaluation (trim state, trim Jacobian,
// response) reaches the same trimmed state as from scratch, with fewer response solves.
TEST(BaselineEvaluation, WarmStartFromANearbyDesignGivesTheSameResult) {
  auto rotor = test::baselineRotor();
  rotor.analysis.aerodynamics = model::Aerodynamics::QuasiSteady;
  const auto base = aeroelastic::evaluateRotor(rotor);
  ASSERT_TRUE(base.converged && base.warm_start);
  auto x = model::baselineDesign(rotor);
  x.EIz *= 1.1;
  x.mass *= 0.95;
  const auto nearby = model::applyDesign(rotor, x, "test");
  const auto cold = aeroelastic::evaluateRotor(nearby);
  aeroelastic::EvaluationOptions options;
  options.warm_start = base.warm_start;
  const auto warm = aeroelastic::evaluateRotor(nearby, options);
  ASSERT_TRUE(cold.converged && warm.converged) << cold.failure << warm.failure;
  EXPECT_LT(warm.response_solves, cold.response_solves);
  expectSameTrim(warm, cold, 1e-6, 1e-4);
}

// The warm start carries the response's sensitivity to the trim state, which predicts the start
// of each trim step's response solve. The prediction changes where Newton starts, not where it
// ends: a nearby design warm-started with and without it reaches the same trimmed state.
TEST(BaselineEvaluation, TheResponsePredictionChangesTheStartNotTheResult) {
  auto rotor = test::baselineRotor();
  const auto base = aeroelastic::evaluateRotor(rotor);
  ASSERT_TRUE(base.converged && base.warm_start) << base.failure;
  const Eigen::MatrixXd& sensitivity = base.warm_start->response_sensitivity;
  ASSERT_EQ(sensitivity.rows(), base.warm_start->response->nodalValues().size());
  ASSERT_EQ(sensitivity.cols(), 6);
  EXPECT_TRUE(sensitivity.allFinite());
  EXPECT_GT(sensitivity.leftCols(4).norm(), 0.0);  // the controls and the shaft tilt move it

  auto x = model::baselineDesign(rotor);
  x.GJ *= 1.1;
  const auto nearby = model::applyDesign(rotor, x, "test");
  aeroelastic::EvaluationOptions predicted, unpredicted;
  predicted.warm_start = base.warm_start;
  auto without = std::make_shared<aeroelastic::EvaluationWarmStart>(*base.warm_start);
  without->response_sensitivity.resize(0, 0);
  unpredicted.warm_start = without;
  const auto a = aeroelastic::evaluateRotor(nearby, predicted);
  const auto b = aeroelastic::evaluateRotor(nearby, unpredicted);
  ASSERT_TRUE(a.converged && b.converged) << a.failure << b.failure;
  expectSameTrim(a, b, 1e-7, 1e-5);
}

// The trim is an inexact Newton iteration: a trim step's response is converged only to a
// fraction of the trim residual before the step (docs/performance.md). The response behind an
// accepted trim is still converged to the full FET tolerance.
TEST(BaselineEvaluation, TheAcceptedTrimRestsOnAFullyConvergedResponse) {
  const response::FetOptions fet;
  const auto e = aeroelastic::evaluateRotor(test::baselineRotor());
  ASSERT_TRUE(e.converged) << e.failure;
  EXPECT_TRUE(e.response.converged);
  EXPECT_LT(e.response.change, fet.tolerance);
  EXPECT_LT(e.response.residual, fet.residual_tolerance);
  for (const double r : e.trim.residual)
    EXPECT_LT(std::abs(r), 1e-8);
}

// Issue 5: refining the time mesh, the modes or the aerodynamic stations changes the 4/rev hub
// loads by less than 1 %, with quasi-steady and with unsteady aerodynamics (docs/evaluation.md,
// "Discretisation sensitivity"). The preset's 12 time elements (at the paper's 8 some corners of
// the design space do not converge with the free wake, and at 9 the unsteady Mz is 1.3 % off;
// with the linear memory march of engine 0.3.6 the preset needed 16), 9 modes (the 9th, the fourth
// flap mode at 13.9/rev, moves the 4/rev Fz by 2.4 %) and 8 + 15 stations against finer ones.
namespace {

void expectRefinementBelowOnePercent(model::Aerodynamics aerodynamics,
                                     const std::function<void(model::AnalysisSettings&)>& refine) {
  auto rotor = test::baselineRotor();
  rotor.analysis.aerodynamics = aerodynamics;
  const auto coarse = aeroelastic::evaluateRotor(rotor);
  refine(rotor.analysis);
  const auto fine = aeroelastic::evaluateRotor(rotor);
  ASSERT_TRUE(coarse.converged && fine.converged) << coarse.failure << fine.failure;
  for (std::size_t c = 0; c < 6; ++c) {
    EXPECT_NEAR(coarse.vibratory.normalized[c], fine.vibratory.normalized[c],
                0.01 * fine.vibratory.normalized[c])
        << loads::kLoadNames[c];
  }
}

void twiceTheTimeElements(model::AnalysisSettings& a) {
  ASSERT_EQ(a.time_elements, 12);
  a.time_elements = 24;
}

void fourTimesTheTimeElements(model::AnalysisSettings& a) {
  ASSERT_EQ(a.time_elements, 12);
  a.time_elements = 48;
}

void moreModes(model::AnalysisSettings& a) {
  ASSERT_EQ(a.modes, 9);
  a.modes = 12;
}

// An odd count puts a station at the segment's middle, x = 0.25, and with the segment ending at
// 0.4 (engine 0.3.5) at x = mu = 0.3, where the reverse-flow circle touches the span.
void oddRootStations(model::AnalysisSettings& a) {
  ASSERT_EQ(a.aero_root_stations, 8);
  a.aero_root_stations = 9;
}

void moreStations(model::AnalysisSettings& a) {
  ASSERT_EQ(a.aero_root_stations, 8);
  ASSERT_EQ(a.aero_stations, 15);
  a.aero_root_stations = 16;
  a.aero_stations = 30;
}

}  // namespace

// 12 -> 48 as well: a jump in the airloads (at u_t = 0 up to engine 0.3.6) makes the loads' error
// fall like h only, with a sign set by where the quadrature points fall, so two meshes can agree
// by chance (docs/aerodynamics.md, "Continuous at u_t = 0").
TEST(BaselineEvaluation, TimeMeshRefinementChangesVibratoryLoadsBelowOnePercent) {
  expectRefinementBelowOnePercent(model::Aerodynamics::QuasiSteady, twiceTheTimeElements);
  expectRefinementBelowOnePercent(model::Aerodynamics::Unsteady, twiceTheTimeElements);
  expectRefinementBelowOnePercent(model::Aerodynamics::Unsteady, fourTimesTheTimeElements);
}

TEST(BaselineEvaluation, ModeRefinementChangesVibratoryLoadsBelowOnePercent) {
  expectRefinementBelowOnePercent(model::Aerodynamics::QuasiSteady, moreModes);
  expectRefinementBelowOnePercent(model::Aerodynamics::Unsteady, moreModes);
}

// Before the composite rule (15 Gauss points on [0.2, 1]) 15 -> 30 stations changed the 4/rev
// Mz by 2.7 % (quasi-steady) and the 4/rev Fz by 6.6 % (unsteady): the airloads change steeply
// with x where the retreating blade passes through reverse flow.
TEST(BaselineEvaluation, StationRefinementChangesVibratoryLoadsBelowOnePercent) {
  expectRefinementBelowOnePercent(model::Aerodynamics::QuasiSteady, moreStations);
  expectRefinementBelowOnePercent(model::Aerodynamics::Unsteady, moreStations);
}

// With the root segment ending at 0.4 (engine 0.3.5), 8 -> 9 root stations moved the unsteady 4/rev
// Fz by 5 % (0.00575 -> 0.00604) and Mx by 4 % (0.0270 -> 0.0259): the station at x = mu.
TEST(BaselineEvaluation, AnOddRootStationCountChangesVibratoryLoadsBelowOnePercent) {
  expectRefinementBelowOnePercent(model::Aerodynamics::QuasiSteady, oddRootStations);
  expectRefinementBelowOnePercent(model::Aerodynamics::Unsteady, oddRootStations);
}
