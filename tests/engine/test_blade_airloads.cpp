// BladeAirloads: the composite spanwise rule (a root segment through the reverse-flow region and
// the outboard span) and the hand-over from the indicial model's dynamic coefficients to its
// static ones at large angles (analysis_settings.hpp, docs/aerodynamics.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "rotorstudio/aero/indicial_model.hpp"
#include "rotorstudio/aero/quasi_steady.hpp"
#include "rotorstudio/aeroelastic/blade_airloads.hpp"
#include "rotorstudio/inflow/inflow_state.hpp"
#include "rotorstudio/inflow/uniform_inflow.hpp"
#include "support/test_rotors.hpp"

using namespace rotorstudio;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// The sum of w_j f(x_j) over the airload stations.
template <class F>
double integrate(const aeroelastic::BladeAirloads& airloads, F f) {
  double sum = 0.0;
  for (std::size_t j = 0; j < airloads.stations().size(); ++j)
    sum += airloads.weights()[j] * f(airloads.stations()[j]);
  return sum;
}

model::RotorSpec withoutTipLoss() {
  auto rotor = test::baselineRotor();
  rotor.analysis.tip_loss = false;
  return rotor;
}

inflow::UniformInflow uniformInflow(double ct) {
  inflow::UniformInflow inflow;
  inflow::InflowState state;
  state.ct = ct;
  inflow.update(state);
  return inflow;
}

// The baseline's unsteady airloads without tip loss in a uniform inflow, and a station at rest.
struct UnsteadySetup {
  model::RotorSpec rotor = withoutTipLoss();
  aeroelastic::BladeAirloads airloads{rotor};
  inflow::UniformInflow inflow = uniformInflow(0.005);
  // Eigen leaves a matrix uninitialised, so the motion is zeroed explicitly.
  aeroelastic::StationMotion still{Eigen::Matrix<double, 6, 1>::Zero(),
                                   Eigen::Matrix<double, 6, 1>::Zero()};
  aero::IndicialModel model{rotor.airfoil, aero::IndicialOptions::beddoes()};
};

}  // namespace

TEST(BladeAirloads, CompositeRuleHasARootSegmentAndIntegratesPolynomialsExactly) {
  const auto rotor = test::baselineRotor();
  ASSERT_EQ(rotor.analysis.aero_root_stations, 8);
  ASSERT_EQ(rotor.analysis.aero_stations, 15);
  ASSERT_DOUBLE_EQ(rotor.analysis.aero_root_segment_end, 0.3);  // at mu: the reverse-flow circle
  const aeroelastic::BladeAirloads airloads(rotor);
  const auto& x = airloads.stations();
  ASSERT_EQ(x.size(), 23u);
  int inner = 0;
  for (std::size_t j = 0; j < x.size(); ++j) {
    EXPECT_GT(x[j], rotor.root_cutout);
    EXPECT_LT(x[j], 1.0);
    if (j > 0) {
      EXPECT_GT(x[j], x[j - 1]);
    }
    inner += x[j] < 0.3 ? 1 : 0;
  }
  EXPECT_EQ(inner, 8);
  // Gauss-Legendre with 8 and 15 points is exact to degree 15 on each segment.
  const double a = rotor.root_cutout;
  EXPECT_NEAR(integrate(airloads, [](double) { return 1.0; }), 1.0 - a, 1e-14);
  EXPECT_NEAR(integrate(airloads, [](double r) { return std::pow(r, 15); }),
              (1.0 - std::pow(a, 16)) / 16.0, 1e-14);
  // A kink at the segment boundary is integrated exactly too (piecewise polynomial).
  const auto kink = [](double r) { return std::abs(r - 0.3); };
  EXPECT_NEAR(integrate(airloads, kink), 0.5 * (0.1 * 0.1 + 0.7 * 0.7), 1e-14);
}

TEST(BladeAirloads, TheFreeWakeHasItsOwnStationCounts) {
  auto rotor = test::baselineRotor();
  ASSERT_EQ(rotor.analysis.free_wake.aero_root_stations, 8);
  ASSERT_EQ(rotor.analysis.free_wake.aero_stations, 30);
  rotor.analysis.inflow = model::InflowKind::FreeWake;
  const aeroelastic::BladeAirloads wake(rotor);
  const auto& x = wake.stations();
  ASSERT_EQ(x.size(), 38u);
  EXPECT_EQ(std::count_if(x.begin(), x.end(), [](double r) { return r < 0.3; }), 8);
  // Gauss-Legendre with 8 and 30 points: exact to degree 15 on the root segment, 59 outboard.
  const auto kinked = [](double r) { return r < 0.3 ? std::pow(r, 15) : std::pow(r, 31); };
  EXPECT_NEAR(integrate(wake, kinked),
              (std::pow(0.3, 16) - std::pow(rotor.root_cutout, 16)) / 16.0 +
                  (1.0 - std::pow(0.3, 32)) / 32.0,
              1e-14);
  // The analysis' own counts are the other inflow models', and only theirs.
  for (const auto kind : {model::InflowKind::Uniform, model::InflowKind::Linear}) {
    rotor.analysis.inflow = kind;
    EXPECT_EQ(aeroelastic::BladeAirloads(rotor).stations().size(), 23u);
  }
  rotor.analysis.inflow = model::InflowKind::FreeWake;
  rotor.analysis.free_wake.aero_root_stations = 0;
  rotor.analysis.free_wake.aero_stations = 12;
  EXPECT_EQ(aeroelastic::BladeAirloads(rotor).stations().size(), 12u);
}

TEST(BladeAirloads, NoRootSegmentWhenItIsSwitchedOffOrInsideTheCutOut) {
  auto rotor = test::baselineRotor();
  rotor.analysis.aero_root_stations = 0;
  const aeroelastic::BladeAirloads single(rotor);
  EXPECT_EQ(single.stations().size(), 15u);
  EXPECT_NEAR(integrate(single, [](double) { return 1.0; }), 1.0 - rotor.root_cutout, 1e-14);

  rotor = test::baselineRotor();
  rotor.root_cutout = 0.45;  // outboard of aero_root_segment_end = 0.3
  const aeroelastic::BladeAirloads outboard(rotor);
  EXPECT_EQ(outboard.stations().size(), 15u);
  EXPECT_GT(outboard.stations().front(), 0.45);
  EXPECT_NEAR(integrate(outboard, [](double) { return 1.0; }), 0.55, 1e-14);
}

TEST(SmoothFade, IsOneThenASmoothStepThenZero) {
  EXPECT_EQ(aero::smoothFade(0.1, 0.2, 0.4), 1.0);
  EXPECT_EQ(aero::smoothFade(-0.2, 0.2, 0.4), 1.0);
  EXPECT_DOUBLE_EQ(aero::smoothFade(0.3, 0.2, 0.4), 0.5);
  EXPECT_DOUBLE_EQ(aero::smoothFade(-0.3, 0.2, 0.4), 0.5);
  EXPECT_EQ(aero::smoothFade(0.4, 0.2, 0.4), 0.0);
  EXPECT_EQ(aero::smoothFade(1.0, 0.2, 0.4), 0.0);
  // C1 at both ends: the slope next to them is small.
  EXPECT_NEAR(aero::smoothFade(0.2 + 1e-6, 0.2, 0.4), 1.0, 1e-9);
  EXPECT_NEAR(aero::smoothFade(0.4 - 1e-6, 0.2, 0.4), 0.0, 1e-9);
  EXPECT_EQ(aero::attachedFlowFade(50.0 * kDeg), 1.0);
  EXPECT_NEAR(aero::attachedFlowFade(75.0 * kDeg), 0.5, 1e-12);
}

// The coefficients with an unsteady memory: the indicial model's dynamic ones below
// indicial_fade_start (30 deg), their mean with its static ones (the steady state at the same
// input) half way (40 deg), the static ones beyond indicial_fade_end (50 deg).
TEST(BladeAirloads, DynamicCoefficientsHandOverToStaticOnesAtLargeAngles) {
  const UnsteadySetup setup;
  const auto& [rotor, airloads, inflow, still, model] = setup;
  ASSERT_NEAR(rotor.analysis.indicial_fade_start, 30.0 * kDeg, 1e-12);
  ASSERT_NEAR(rotor.analysis.indicial_fade_end, 50.0 * kDeg, 1e-12);
  ASSERT_TRUE(airloads.unsteady());
  const std::size_t j = 12;
  // The airfoil angle at zero collective fixes the collective for a wanted angle.
  const aeroelastic::StationInflow air =
      airloads.stationInflow({0.0, aeroelastic::OperatingPoint{}}, inflow);
  const double alpha_at_zero =
      airloads.sectionLoads(j, still, {0.0, aeroelastic::OperatingPoint{}}, 0.0, air).alpha;
  for (const double alpha_deg : {10.0, 40.0, 60.0}) {
    aeroelastic::OperatingPoint op;
    op.theta0 = alpha_deg * kDeg - alpha_at_zero;
    const auto input = airloads.indicialInput(j, still, {0.0, op}, 0.0, air);
    ASSERT_TRUE(input.has_value());
    const aero::IndicialState steady = model.steadyState(*input);
    aero::IndicialState memory = steady;
    memory.x = -0.1;  // a lift deficiency and impulsive loads, so that the two differ
    memory.cn_alpha = 0.3;
    const auto loads = airloads.sectionLoads(j, still, {0.0, op}, 0.0, air, &memory);
    ASSERT_NEAR(loads.alpha, alpha_deg * kDeg, 1e-12);
    const aero::SectionCoefficients dynamic = model.coefficients(memory).section;
    const aero::SectionCoefficients static_ = model.coefficients(steady).section;
    ASSERT_GT(std::abs(dynamic.cl - static_.cl), 0.05) << alpha_deg;
    const double w = alpha_deg < 30.0 ? 1.0 : alpha_deg < 50.0 ? 0.5 : 0.0;
    EXPECT_NEAR(loads.coefficients.cl, w * dynamic.cl + (1 - w) * static_.cl, 1e-12) << alpha_deg;
    EXPECT_NEAR(loads.coefficients.cm, w * dynamic.cm + (1 - w) * static_.cm, 1e-12) << alpha_deg;
    EXPECT_NEAR(loads.coefficients.cd, w * dynamic.cd + (1 - w) * static_.cd, 1e-12) << alpha_deg;
  }
}

// With a memory the airloads stay continuous where u_t changes sign (the march resets the memory
// there, unsteady_section.hpp) and where the flow reverses, at 90 deg (docs/aerodynamics.md,
// "Continuous at u_t = 0"). Pitched nose up by 10 deg, a root station on the retreating blade
// (psi = 270 deg) meets the wind leading edge first down to u_t = -u_p tan(10 deg); the advance
// ratio moves u_t = x cos(beta_p) - mu through both points. Up to engine 0.3.6 the loads jumped at
// u_t = 0 from the static Kirchhoff lift to the quasi-steady one, 2.8 times larger at the
// station's -80 deg, which made the unsteady 4/rev loads depend on the time mesh; and at 90 deg a
// pitch rate left a jump in the drag (the indicial polar at alpha_3/4, the quasi-steady at alpha).
TEST(BladeAirloads, UnsteadyLoadsAreContinuousWhereUtChangesSignAndWhereTheFlowReverses) {
  const UnsteadySetup setup;
  const auto& [rotor, airloads, inflow, still, model] = setup;
  ASSERT_TRUE(airloads.unsteady());
  const std::size_t j = 3;  // in the root segment
  const double x = airloads.stations()[j];
  aeroelastic::OperatingPoint op;
  op.theta0 = 10.0 * kDeg - rotor.twistAt(x);
  op.theta1c = 0.05;  // a pitch rate at 270 deg, 0.05 per rad: the static state's alpha_3/4 > alpha
  const aeroelastic::Azimuth at(1.5 * std::numbers::pi, op);
  const aeroelastic::StationInflow air = airloads.stationInflow(at, inflow);
  // Any memory will do: its share of the loads is zero at these angles (beyond 50 deg).
  aero::IndicialState memory = model.steadyState({});
  memory.x = -0.1;
  memory.cn_alpha = 0.3;
  const auto loads = [&](double mu) {
    return airloads.sectionLoads(j, still, at, mu, air, &memory);
  };
  const auto jump = [&](double mu_before, double mu_after) {
    const auto a = loads(mu_before), b = loads(mu_after);
    const Eigen::Vector3d before(a.lift, a.drag, a.moment), after(b.lift, b.drag, b.moment);
    return (after - before).cwiseAbs().maxCoeff() / before.cwiseAbs().maxCoeff();
  };
  const double sign_change = x * std::cos(rotor.precone);  // the mu of u_t = 0
  const double eps = 1e-10;
  ASSERT_FALSE(loads(sign_change + eps).reversed);
  EXPECT_LT(jump(sign_change - eps, sign_change + eps), 1e-6);
  // The reversal, by bisection on mu beyond u_t = 0.
  double forward = sign_change, reversed = sign_change + 0.05;
  ASSERT_TRUE(loads(reversed).reversed);
  while (reversed - forward > eps) {
    const double mid = 0.5 * (forward + reversed);
    (loads(mid).reversed ? reversed : forward) = mid;
  }
  EXPECT_GT(forward - sign_change, 1e-3);  // a forward-flow stretch with u_t < 0
  EXPECT_LT(jump(forward, reversed), 1e-6);
}
