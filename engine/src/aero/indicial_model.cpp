#include "rotorstudio/aero/indicial_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "rotorstudio/aero/compressibility.hpp"
#include "rotorstudio/aero/kirchhoff.hpp"
#include "rotorstudio/aero/lag_step.hpp"
#include "rotorstudio/aero/quasi_steady.hpp"

namespace rotorstudio::aero {
namespace {

// Floor on the Mach number in the impulsive time constants T = 2 M K (semi-chords).
constexpr double kImpulseMachFloor = 1e-3;

using detail::LagStep;
using detail::lagStep;

}  // namespace

IndicialModel::IndicialModel(const Airfoil& airfoil, const IndicialOptions& options)
    : airfoil_(airfoil), options_(options) {
  options_.validate();
}

IndicialModel::MachTerms IndicialModel::machTerms(double mach) const {
  const double m = cappedMach(mach);
  const double beta2 = compressibilityBetaSquared(m);
  const double ab = options_.a1 * options_.b1 + options_.a2 * options_.b2;
  MachTerms t{};
  t.decay1 = options_.b1 * beta2;
  t.decay2 = options_.b2 * beta2;
  // K_alpha = 0.75 / d_alpha, K_q = 0.75 / d_q and T_I = 2 M K, so 1 / T_I = d / (1.5 M).
  t.d_alpha = (1.0 - m) + std::numbers::pi * beta2 * m * m * ab;
  t.d_q = (1.0 - m) + 2.0 * std::numbers::pi * beta2 * m * m * ab;
  t.per_mach = 1.0 / std::max(m, kImpulseMachFloor);
  t.rate_alpha = t.d_alpha * t.per_mach / 1.5;
  t.rate_q = t.d_q * t.per_mach / 1.5;
  return t;
}

IndicialState IndicialModel::steadyState(const IndicialInput& input) const {
  IndicialState state;
  state.f = separationPoint(input.alphaThreeQuarter(), airfoil_);
  state.input = input;
  return state;
}

UnsteadyCoefficients IndicialModel::coefficients(const IndicialState& state) const {
  const double cn_alpha = airfoil_.lift_slope * prandtlGlauertFactor(state.input.mach);
  UnsteadyCoefficients c;
  c.alpha_effective = state.effectiveAngle();
  c.separation_point = state.f;
  c.cn_circulatory = cn_alpha * c.alpha_effective * kirchhoffFactor(state.f);
  c.cn_noncirculatory = state.cn_alpha + state.cn_q;
  c.section.cl = c.cn_circulatory + c.cn_noncirculatory;
  c.section.cm = airfoil_.cm0 - 0.25 * state.cn_alpha;
  // Toward 90 deg the attached-flow loads fade out as in the quasi-steady model, so that forward
  // and reverse flow meet continuously (quasi_steady.hpp): the lift and the moment to zero, the
  // drag polar from the effective angle to the quasi-steady model's geometric one (at 90 deg a
  // pitch rate or a lag of the effective angle would otherwise leave a jump in the drag).
  const double fade = attachedFlowFade(state.input.alpha);
  const double alpha = state.input.alpha;
  c.section.cl *= fade;
  c.section.cm *= fade;
  const double alpha_squared =
      alpha * alpha + fade * (c.alpha_effective * c.alpha_effective - alpha * alpha);
  c.section.cd = airfoil_.cd0 + airfoil_.cd2 * alpha_squared;
  return c;
}

MemoryStep IndicialModel::memoryStep(double mach, double ds) const {
  const MachTerms t = machTerms(mach);
  MemoryStep m;
  const std::array<double, 4> rate = {t.decay1, t.decay2, t.rate_alpha, t.rate_q};
  // Step responses: A1 and A2 alpha_3/4 (deficiency), 4 alpha / M and 2 pitch_rate / M
  // (impulsive loads; q = 2 pitch_rate), each reached through its ramp weight.
  const std::array<double, 4> step = {options_.a1, options_.a2, 4.0 * t.per_mach, 2.0 * t.per_mach};
  for (std::size_t v = 0; v < 4; ++v) {
    const LagStep l = lagStep(rate[v] * ds);
    m.decay[v] = l.decay;
    m.gain[v] = step[v] * l.ramp;
  }
  m.ds = ds;
  return m;
}

UnsteadyCoefficients IndicialModel::advance(IndicialState& state, const IndicialInput& next,
                                            double ds) const {
  advanceState(state, next, ds);
  return coefficients(state);
}

MemoryStep IndicialModel::advanceState(IndicialState& state, const IndicialInput& next,
                                       double ds) const {
  const auto target = [&] { return separationPoint(state.effectiveAngle(), airfoil_); };
  const double target_from = target();
  const MemoryStep m = advanceLinear(state, next, ds);
  state.f = lagSeparation(state.f, target_from, target(), ds).f;
  return m;
}

MemoryStep IndicialModel::advanceLinear(IndicialState& state, const IndicialInput& next,
                                        double ds) const {
  const MemoryStep m = memoryStep(next.mach, ds);
  const double d_alpha34 = next.alphaThreeQuarter() - state.input.alphaThreeQuarter();
  const double d_alpha = next.alpha - state.input.alpha;
  const double d_pitch_rate = next.pitch_rate - state.input.pitch_rate;
  using V = MemoryStep::Variable;
  state.x = m.decay[V::kX] * state.x + m.gain[V::kX] * d_alpha34;
  state.y = m.decay[V::kY] * state.y + m.gain[V::kY] * d_alpha34;
  state.cn_alpha = m.decay[V::kCnAlpha] * state.cn_alpha + m.gain[V::kCnAlpha] * d_alpha;
  state.cn_q = m.decay[V::kCnQ] * state.cn_q + m.gain[V::kCnQ] * d_pitch_rate;
  state.input = next;
  return m;
}

SeparationLagStep IndicialModel::lagSeparation(double f, double target_from, double target_to,
                                               double ds) const {
  // Exact update of f' = (target - f) / T_f for a target linear over the step (Leishman 2006
  // ch. 8 recursive form, ramp-invariant variant).
  const LagStep l = lagStep(ds / options_.separation_lag);
  return {l.decay * f + (1.0 - l.decay) * target_from + (target_to - target_from) * (1.0 - l.ramp),
          l.decay};
}

IndicialDerivative IndicialModel::derivative(const IndicialState& state,
                                             const IndicialInputRate& rate) const {
  const MachTerms t = machTerms(state.input.mach);
  const double alpha34_rate = rate.alpha + rate.pitch_rate;
  const double alpha_e = state.effectiveAngle();
  IndicialDerivative d;
  d.x = options_.a1 * alpha34_rate - t.decay1 * state.x;
  d.y = options_.a2 * alpha34_rate - t.decay2 * state.y;
  d.cn_alpha = (8.0 * (0.75 / t.d_alpha) * rate.alpha - state.cn_alpha) * t.rate_alpha;
  d.cn_q = (2.0 * (0.75 / t.d_q) * 2.0 * rate.pitch_rate - state.cn_q) * t.rate_q;
  d.f = (separationPoint(alpha_e, airfoil_) - state.f) / options_.separation_lag;
  return d;
}

}  // namespace rotorstudio::aero
