// Section aerodynamics: quasi-steady loads, compressibility, tip loss, Kirchhoff separation, the
// indicial model's two driving forms, reverse flow and bad options.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "rotorstudio/aero/compressibility.hpp"
#include "rotorstudio/aero/indicial_model.hpp"
#include "rotorstudio/aero/kirchhoff.hpp"
#include "rotorstudio/aero/quasi_steady.hpp"
#include "rotorstudio/aero/tip_loss.hpp"
#include "rotorstudio/aero/unsteady_section.hpp"
#include "rotorstudio/input_error.hpp"

namespace {

namespace aero = rotorstudio::aero;
using std::numbers::pi;
constexpr double kDeg = pi / 180.0;

void expectFinite(const aero::SectionLoads& l) {
  EXPECT_TRUE(std::isfinite(l.lift) && std::isfinite(l.drag) && std::isfinite(l.moment) &&
              std::isfinite(l.out_of_plane) && std::isfinite(l.in_plane) &&
              std::isfinite(l.alpha) && std::isfinite(l.mach))
      << l.lift << " " << l.drag << " " << l.moment << " " << l.out_of_plane << " " << l.in_plane;
}

TEST(SectionLoads, QuasiSteadyMatchesClosedForm) {
  const aero::Airfoil airfoil;
  aero::SectionScaling scaling;
  scaling.tip_mach = 0.6;
  const aero::SectionFlow flow{0.8, 0.05, 0.12};
  const aero::SectionLoads l = aero::quasiSteadyLoads(flow, airfoil, scaling);
  const double u = std::hypot(0.8, 0.05);
  const double phi = std::atan2(0.05, 0.8);
  const double alpha = 0.12 - phi;
  const double k = scaling.lock_number / (6.0 * scaling.lock_lift_slope);
  const double cl = airfoil.lift_slope / std::sqrt(1.0 - std::pow(0.6 * u, 2)) * alpha;
  const double cd = airfoil.cd0 + airfoil.cd2 * alpha * alpha;
  EXPECT_NEAR(l.alpha, alpha, 1e-15);
  EXPECT_NEAR(l.lift, k * u * u * cl, 1e-14);
  EXPECT_NEAR(l.drag, k * u * u * cd, 1e-14);
  EXPECT_NEAR(l.moment, k * u * u * scaling.chord * airfoil.cm0, 1e-14);
  EXPECT_NEAR(l.out_of_plane, l.lift * std::cos(phi) - l.drag * std::sin(phi), 1e-14);
  EXPECT_NEAR(l.in_plane, -(l.lift * std::sin(phi) + l.drag * std::cos(phi)), 1e-14);
  EXPECT_FALSE(l.reversed);
}

TEST(SectionLoads, DownFlowReducesAngleOfAttack) {
  const aero::Airfoil airfoil;
  const aero::SectionScaling scaling;
  const double up = aero::quasiSteadyLoads({1.0, -0.02, 0.1}, airfoil, scaling).lift;
  const double down = aero::quasiSteadyLoads({1.0, 0.02, 0.1}, airfoil, scaling).lift;
  EXPECT_GT(up, down);
}

TEST(SectionLoads, PrandtlGlauertFactorAndCap) {
  EXPECT_DOUBLE_EQ(aero::prandtlGlauertFactor(0.0), 1.0);
  EXPECT_NEAR(aero::prandtlGlauertFactor(0.5), 1.0 / std::sqrt(0.75), 1e-15);
  EXPECT_NEAR(aero::prandtlGlauertFactor(0.9), 1.0 / std::sqrt(0.19), 1e-14);
  EXPECT_DOUBLE_EQ(aero::prandtlGlauertFactor(0.97), aero::prandtlGlauertFactor(0.9));
  EXPECT_DOUBLE_EQ(aero::prandtlGlauertFactor(3.0), aero::prandtlGlauertFactor(0.9));
  EXPECT_DOUBLE_EQ(aero::localMach(0.65, 1.2), 0.65 * 1.2);
  // On the lift: tip Mach 0.6 at U = 1 scales c_l by 1/sqrt(1 - 0.36) = 1.25.
  const aero::Airfoil airfoil;
  aero::SectionScaling incompressible, compressible;
  incompressible.tip_mach = 0.0;
  compressible.tip_mach = 0.6;
  const aero::SectionFlow flow{1.0, 0.0, 0.1};
  EXPECT_NEAR(aero::quasiSteadyLoads(flow, airfoil, compressible).coefficients.cl /
                  aero::quasiSteadyLoads(flow, airfoil, incompressible).coefficients.cl,
              1.25, 1e-14);
}

TEST(SectionLoads, MachNearOneGivesFiniteLoads) {
  const aero::Airfoil airfoil;
  aero::SectionScaling scaling;
  scaling.tip_mach = 0.95;
  const aero::SectionLoads l = aero::quasiSteadyLoads({1.05, 0.03, 0.05}, airfoil, scaling);
  expectFinite(l);
  EXPECT_NEAR(l.coefficients.cl, airfoil.lift_slope / std::sqrt(0.19) * l.alpha, 1e-13);
}

TEST(SectionLoads, ReverseFlowReversesLiftAndDrag) {
  const aero::Airfoil airfoil;
  const aero::SectionScaling scaling;
  // Air from the trailing edge, nose-up pitch: the section flies backwards nose-down.
  const aero::SectionLoads l = aero::quasiSteadyLoads({-0.3, 0.0, 0.1}, airfoil, scaling);
  expectFinite(l);
  EXPECT_TRUE(l.reversed);
  EXPECT_NEAR(l.alpha, 0.1, 1e-15);  // measured from the trailing edge
  EXPECT_LT(l.out_of_plane, 0.0);    // lift pushes down
  EXPECT_GT(l.in_plane, 0.0);        // drag opposes the motion toward the trailing edge
  EXPECT_NEAR(l.coefficients.cm, -airfoil.cm0 + 0.5 * l.coefficients.cl, 1e-15);
  // Mirror image: the same magnitudes as forward flow at the same airfoil angle.
  const aero::SectionLoads forward = aero::quasiSteadyLoads({0.3, 0.0, 0.1}, airfoil, scaling);
  EXPECT_NEAR(l.out_of_plane, -forward.out_of_plane, 1e-15);
  EXPECT_NEAR(l.in_plane, -forward.in_plane, 1e-15);
}

TEST(SectionLoads, ZeroAndEdgeOnVelocitiesGiveFiniteLoads) {
  const aero::Airfoil airfoil;
  const aero::SectionScaling scaling;
  const aero::SectionLoads still = aero::quasiSteadyLoads({0.0, 0.0, 0.2}, airfoil, scaling);
  expectFinite(still);
  EXPECT_EQ(still.lift, 0.0);
  EXPECT_EQ(still.out_of_plane, 0.0);
  EXPECT_EQ(still.in_plane, 0.0);
  for (const double u_p : {-0.1, 0.0, 0.1}) {
    expectFinite(aero::quasiSteadyLoads({0.0, u_p, 0.1}, airfoil, scaling));
    expectFinite(aero::quasiSteadyLoads({-1e-300, u_p, -0.1}, airfoil, scaling));
  }
}

TEST(TipLoss, PrandtlFactorRangeAndLimits) {
  const double phi = 0.06;
  EXPECT_EQ(aero::prandtlTipLoss(1.0, 4, phi), 0.0);
  EXPECT_NEAR(aero::prandtlTipLoss(0.5, 4, phi), 1.0, 1e-7);  // 1 - (2/pi) e^-16.7
  double previous = 1.0;
  for (double x = 0.0; x <= 1.0; x += 0.01) {
    const double f = aero::prandtlTipLoss(x, 4, phi);
    EXPECT_GE(f, 0.0);
    EXPECT_LE(f, 1.0);
    EXPECT_LE(f, previous + 1e-15);
    previous = f;
  }
  const double x = 0.98;
  EXPECT_NEAR(aero::prandtlTipLoss(x, 4, phi),
              (2.0 / pi) * std::acos(std::exp(-4.0 * (1.0 - x) / (2.0 * phi))), 1e-15);
  EXPECT_EQ(aero::prandtlTipLoss(0.9, 4, 0.0), 1.0);
  EXPECT_GT(aero::prandtlTipLoss(0.99, 4, 0.0), 0.0);
  EXPECT_NEAR(aero::prandtlTipLoss(0.98, 4, -phi), aero::prandtlTipLoss(0.98, 4, phi), 1e-15);
}

// Below alpha1 - 2 S1 (9 deg for the defaults) f >= 1 - 0.3 e^-2 = 0.959 and the static Kirchhoff
// normal force is within 2.1 % of the linear c_n,alpha alpha; above alpha1 it falls toward the
// fully separated value 0.36 c_n,alpha alpha.
TEST(Kirchhoff, RecoversLinearLiftBelowBreakAndSeparatesAbove) {
  const aero::Airfoil a;
  for (double alpha = -(a.alpha1 - 2.0 * a.s1); alpha <= a.alpha1 - 2.0 * a.s1;
       alpha += 0.2 * kDeg) {
    const double f = aero::separationPoint(alpha, a);
    EXPECT_GE(f, 1.0 - 0.3 * std::exp(-2.0) - 1e-15);
    EXPECT_GE(aero::kirchhoffFactor(f), 0.979);
    EXPECT_LE(aero::kirchhoffFactor(f), 1.0);
  }
  EXPECT_NEAR(aero::separationPoint(a.alpha1, a), 0.7, 1e-15);
  EXPECT_NEAR(aero::separationPoint(a.alpha1 + 1e-12, a), 0.7, 1e-9);
  EXPECT_NEAR(aero::separationPoint(a.alpha1 + 5.0 * a.s2, a), 0.04 + 0.66 * std::exp(-5.0), 1e-15);
  EXPECT_NEAR(aero::kirchhoffFactor(aero::separationPoint(60.0 * kDeg, a)), 0.36, 1e-6);
  EXPECT_DOUBLE_EQ(aero::kirchhoffFactor(1.0), 1.0);
}

TEST(Kirchhoff, LaggedSeparationPointRelaxesWithTf) {
  const aero::Airfoil airfoil;
  for (const double tf : {3.0, 6.0}) {
    aero::IndicialOptions options;
    options.separation_lag = tf;
    const aero::IndicialModel model(airfoil, options);
    const aero::IndicialInput in{20.0 * kDeg, 0.0, 0.4};
    aero::IndicialState state = model.steadyState(in);
    const double target = state.f;
    ASSERT_LT(target, 0.5);
    state.f = 1.0;  // attached, then held at 20 deg
    double s = 0.0;
    for (int n = 0; n < 12; ++n) {
      model.advance(state, in, 0.5);
      s += 0.5;
      EXPECT_NEAR(state.f, target + (1.0 - target) * std::exp(-s / tf), 1e-12) << s;
    }
  }
}

// The recursive update and a fine RK4 integration of the derivative form agree for a smooth input.
TEST(IndicialLift, AdvanceAgreesWithDerivativeForm) {
  const aero::IndicialModel model(aero::Airfoil{}, aero::IndicialOptions::beddoes());
  const double mach = 0.5, k = 0.2, a0 = 12.0 * kDeg, q0 = 0.01;
  const auto input = [&](double s) {
    return aero::IndicialInput{a0 * std::sin(k * s), q0 * std::cos(k * s), mach};
  };
  const auto rate = [&](double s) {
    return aero::IndicialInputRate{a0 * k * std::cos(k * s), -q0 * k * std::sin(k * s)};
  };
  const auto rhs = [&](aero::IndicialState st, double s) {
    st.input = input(s);
    return model.derivative(st, rate(s));
  };
  const auto add = [](aero::IndicialState st, const aero::IndicialDerivative& d, double h) {
    st.x += h * d.x;
    st.y += h * d.y;
    st.cn_alpha += h * d.cn_alpha;
    st.cn_q += h * d.cn_q;
    st.f += h * d.f;
    return st;
  };
  aero::IndicialState marched = model.steadyState(input(0.0));
  aero::IndicialState integrated = marched;
  const double h = 0.002;
  for (int n = 0; n < 20000; ++n) {
    const double s = h * n;
    model.advance(marched, input(s + h), h);
    const auto k1 = rhs(integrated, s);
    const auto k2 = rhs(add(integrated, k1, h / 2), s + h / 2);
    const auto k3 = rhs(add(integrated, k2, h / 2), s + h / 2);
    const auto k4 = rhs(add(integrated, k3, h), s + h);
    integrated = add(integrated, k1, h / 6);
    integrated = add(integrated, k2, h / 3);
    integrated = add(integrated, k3, h / 3);
    integrated = add(integrated, k4, h / 6);
  }
  EXPECT_NEAR(marched.x, integrated.x, 1e-6);
  EXPECT_NEAR(marched.y, integrated.y, 1e-6);
  EXPECT_NEAR(marched.cn_alpha, integrated.cn_alpha, 1e-6);
  EXPECT_NEAR(marched.cn_q, integrated.cn_q, 1e-6);
  EXPECT_NEAR(marched.f, integrated.f, 1e-6);
  EXPECT_GT(std::abs(marched.x), 1e-3);  // the comparison is not of zeros
  EXPECT_LT(marched.f, 0.99);
}

// A root section at mu = 0.4 passes through reverse flow (u_t = 0.25 + 0.4 sin psi); the
// unsteady loads stay finite everywhere, equal the quasi-steady loads in reverse flow, and the
// state leaves reverse flow from rest.
TEST(SectionLoads, UnsteadySectionThroughReverseFlowIsFinite) {
  const aero::Airfoil airfoil;
  const aero::SectionScaling scaling;
  const aero::IndicialModel model(airfoil, aero::IndicialOptions::beddoes());
  const double dpsi = 2.0 * pi / 360.0;
  aero::IndicialState state = model.steadyState({0.1, 0.0, 0.2});
  int reversed = 0, leading_edge_first = 0;
  for (int n = 1; n <= 720; ++n) {
    const double psi = n * dpsi;
    const aero::SectionFlow flow{0.25 + 0.4 * std::sin(psi), 0.04, 0.15 - 0.1 * std::sin(psi)};
    const aero::SectionLoads l =
        aero::unsteadySectionLoads(model, scaling, flow, -0.1 * std::cos(psi), dpsi, state);
    expectFinite(l);
    const aero::SectionLoads qs = aero::quasiSteadyLoads(flow, airfoil, scaling);
    if (l.reversed) {
      ++reversed;
      EXPECT_EQ(l.lift, qs.lift);
      EXPECT_EQ(state.x, 0.0);
    } else if (flow.u_t <= 0.0) {
      // Pitched nose up, the section still meets the wind leading edge first: the memory is
      // reset and the loads are the model's static ones, not the quasi-steady ones (those meet
      // the reverse-flow loads continuously only at 90 deg; unsteady_section.hpp).
      ++leading_edge_first;
      EXPECT_EQ(state.x, 0.0);
      EXPECT_EQ(l.coefficients.cl, model.coefficients(model.steadyState(state.input)).section.cl);
      EXPECT_GT(std::abs(l.lift - qs.lift), 0.1 * std::abs(qs.lift));
    }
  }
  EXPECT_GT(reversed, 50);
  EXPECT_GE(leading_edge_first, 2);
  const aero::SectionFlow still{0.0, 0.0, 0.1};
  expectFinite(aero::unsteadySectionLoads(model, scaling, still, 0.3, dpsi, state));
}

// Bit-identical memories (every dynamic variable and the input they hold at) and steps.
bool sameMemory(const aero::IndicialState& a, const aero::IndicialState& b) {
  return a.x == b.x && a.y == b.y && a.cn_alpha == b.cn_alpha && a.cn_q == b.cn_q && a.f == b.f &&
         a.input.alpha == b.input.alpha && a.input.pitch_rate == b.input.pitch_rate &&
         a.input.mach == b.input.mach;
}

bool sameStep(const aero::MemoryStep& a, const aero::MemoryStep& b) {
  return a.decay == b.decay && a.gain == b.gain && a.reset == b.reset;
}

// The memory-only update (what the periodic response's march uses) leaves the same state and
// reports the same step gains as the update that also computes the loads, in forward and reverse
// flow alike; so does the update that leaves the separation point to the caller, with it lagged by
// IndicialModel::lagSeparation.
TEST(SectionLoads, MemoryOnlyAdvanceMatchesTheLoadsUpdate) {
  const aero::SectionScaling scaling;
  const aero::IndicialModel model(aero::Airfoil{}, aero::IndicialOptions::beddoes());
  const double dpsi = 2.0 * pi / 180.0;
  aero::IndicialState with_loads = model.steadyState({0.1, 0.0, 0.2});
  aero::IndicialState memory_only = with_loads;
  aero::IndicialState deferred = with_loads;  // the separation point lagged by the caller
  int resets = 0;
  const auto target = [&](const aero::IndicialState& s) {
    return aero::separationPoint(s.effectiveAngle(), model.airfoil());
  };
  int reversed = 0;
  for (int n = 1; n <= 360; ++n) {
    const double psi = n * dpsi;
    const aero::SectionFlow flow{0.25 + 0.4 * std::sin(psi), 0.04, 0.15 - 0.1 * std::sin(psi)};
    const double pitch_rate = -0.1 * std::cos(psi);
    aero::MemoryStep step;
    reversed +=
        aero::unsteadySectionLoads(model, scaling, flow, pitch_rate, dpsi, with_loads, &step)
            .reversed;
    const aero::MemoryStep same = aero::advanceSectionMemory(
        model, scaling, flow, aero::flowAngles(flow), pitch_rate, dpsi, memory_only);
    ASSERT_TRUE(sameMemory(memory_only, with_loads)) << n;
    ASSERT_TRUE(sameStep(same, step)) << n;
    const double from = target(deferred);
    const aero::MemoryStep linear =
        aero::advanceSectionMemory(model, scaling, flow, aero::flowAngles(flow), pitch_rate, dpsi,
                                   deferred, aero::SeparationLag::kDeferred);
    resets += step.reset;
    if (!linear.reset)
      deferred.f = model.lagSeparation(deferred.f, from, target(deferred), linear.ds).f;
    ASSERT_TRUE(sameStep(linear, step)) << n;
    ASSERT_TRUE(sameMemory(deferred, with_loads)) << n;
  }
  EXPECT_GT(reversed, 20);
  EXPECT_GE(resets, reversed);   // every reversed step resets the memory
  EXPECT_NE(with_loads.x, 0.0);  // ends in forward flow with memory
}

TEST(AeroInput, BadOptionsNameTheField) {
  aero::IndicialOptions options;
  options.separation_lag = -1.0;
  try {
    options.validate();
    FAIL() << "negative time constant accepted";
  } catch (const rotorstudio::InputError& e) {
    EXPECT_EQ(e.key(), "separation_lag");
    EXPECT_NE(e.problem().find("positive"), std::string::npos);
  }
  options = aero::IndicialOptions::beddoes();
  options.b2 = std::nan("");
  EXPECT_THROW(aero::IndicialModel(aero::Airfoil{}, options), rotorstudio::InputError);

  aero::SectionScaling scaling;
  scaling.tip_mach = 1.2;
  try {
    scaling.validate("rotor.json");
    FAIL() << "tip Mach 1.2 accepted";
  } catch (const rotorstudio::InputError& e) {
    EXPECT_EQ(e.key(), "tip_mach");
    EXPECT_EQ(e.source(), "rotor.json");
  }
  scaling = aero::SectionScaling{};
  scaling.lock_number = std::nan("");
  EXPECT_THROW(scaling.validate(), rotorstudio::InputError);
  EXPECT_NO_THROW(aero::SectionScaling{}.validate());
  EXPECT_NO_THROW(aero::IndicialOptions::jonesWagner().validate());
}

}  // namespace
