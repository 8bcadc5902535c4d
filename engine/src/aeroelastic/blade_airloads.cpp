#include "rotorstudio/aeroelastic/blade_airloads.hpp"

#include <cmath>
#include <stdexcept>

#include "response/gauss_quadrature.hpp"
#include "rotorstudio/aero/quasi_steady.hpp"
#include "rotorstudio/aero/tip_loss.hpp"
#include "rotorstudio/aero/unsteady_section.hpp"

namespace rotorstudio::aeroelastic {

BladeAirloads::BladeAirloads(const model::RotorSpec& rotor)
    : rotor_(rotor), cos_precone_(std::cos(rotor.precone)), sin_precone_(std::sin(rotor.precone)) {
  scaling_.lock_number = rotor.lock_number;
  scaling_.lock_lift_slope = rotor.airfoil.lift_slope;
  scaling_.chord = rotor.chord_over_radius;
  scaling_.tip_mach = rotor.omega_rad_s * rotor.radius_m / kSpeedOfSound;
  scaling_.validate("rotor");
  if (rotor.analysis.aerodynamics == model::Aerodynamics::Unsteady) {
    indicial_.emplace(rotor.airfoil, aero::IndicialOptions::beddoes());
  }
  const model::AnalysisSettings& a = rotor.analysis;
  const model::StationCounts counts = model::airloadStations(a);
  double outer_start = rotor.root_cutout;
  if (counts.root > 0 && a.aero_root_segment_end > rotor.root_cutout) {
    addGaussSegment(rotor.root_cutout, a.aero_root_segment_end, counts.root);
    outer_start = a.aero_root_segment_end;
  }
  addGaussSegment(outer_start, 1.0, counts.outer);
}

void BladeAirloads::addGaussSegment(double from, double to, int points) {
  const auto rule = response::detail::gaussLegendre(points);
  const double half = 0.5 * (to - from);
  for (Eigen::Index i = 0; i < rule.points.size(); ++i) {
    stations_.push_back(from + half * (rule.points(i) + 1.0));
    weights_.push_back(half * rule.weights(i));
  }
}

aero::SectionFlow BladeAirloads::sectionFlow(std::size_t j, const StationMotion& m,
                                             const Azimuth& at, double mu,
                                             const StationInflow& inflow) const {
  const double x = stations_[j];
  const double cb = cos_precone_, sb = sin_precone_;
  const double u = m.s(0), v = m.s(1), w = m.s(2), vx = m.s(3), wx = m.s(4), phi = m.s(5);
  const double lambda = inflow.lambda[j];
  const double cp = at.cos_psi, sp = at.sin_psi;
  const double wx_air = mu * cp * cb - lambda * sb - m.sd(0) + v * cb;
  aero::SectionFlow flow;
  flow.u_t = mu * sp + m.sd(1) + (x + u) * cb - w * sb + vx * wx_air;
  flow.u_p = lambda * cb + mu * cp * sb + m.sd(2) + v * sb + wx * wx_air;
  flow.theta = rotor_.twistAt(x) + at.pitch + phi;
  return flow;
}

StationInflow BladeAirloads::stationInflow(const Azimuth& at, const inflow::InflowModel& inflow,
                                           InflowUse use) const {
  StationInflow out;
  inflow.lambdas(at.psi, stations_, out.lambda);
  if (use == InflowUse::Memory)
    return out;
  out.tip_loss.assign(stations_.size(), 1.0);
  // Prandtl's factor is for inflow models without a tip vortex (docs/model.md section 5), with the
  // local tip inflow angle of the inflow model (hover form).
  if (rotor_.analysis.tip_loss && !inflow.resolvesTipVortex()) {
    const double tip_angle = std::max(std::abs(inflow.lambda(1.0, at.psi)), 1e-3);
    for (std::size_t j = 0; j < stations_.size(); ++j)
      out.tip_loss[j] = aero::prandtlTipLoss(stations_[j], rotor_.blades, tip_angle);
  }
  return out;
}

double BladeAirloads::indicialWeight(const aero::FlowAngles& angles) const {
  return aero::smoothFade(angles.airfoil_alpha, rotor_.analysis.indicial_fade_start,
                          rotor_.analysis.indicial_fade_end);
}

std::optional<aero::IndicialInput> BladeAirloads::inputOf(const aero::FlowAngles& angles,
                                                          double pitch_rate) const {
  // Not in reverse flow (quasi-steady loads there, unsteady_section.hpp), nor without any flow.
  if (!indicial_ || angles.reversed || !(angles.speed > 0.0))
    return std::nullopt;
  aero::IndicialInput input;
  input.alpha = angles.alpha;
  input.mach = scaling_.tip_mach * angles.speed;
  input.pitch_rate = pitch_rate * scaling_.chord / (2.0 * angles.speed);
  return input;
}

std::optional<aero::IndicialInput> BladeAirloads::indicialInput(std::size_t j,
                                                                const StationMotion& m,
                                                                const Azimuth& at, double mu,
                                                                const StationInflow& inflow) const {
  const aero::SectionFlow flow = sectionFlow(j, m, at, mu, inflow);
  const aero::FlowAngles angles = aero::flowAngles(flow);
  if (aero::bypassesMemory(flow, angles))
    return std::nullopt;  // the memory is reset there, its share zero
  return inputOf(angles, at.pitch_rate + m.sd(5));
}

aero::SectionLoads BladeAirloads::sectionLoads(std::size_t j, const StationMotion& m,
                                               const Azimuth& at, double mu,
                                               const StationInflow& inflow,
                                               const aero::IndicialState* memory) const {
  const aero::SectionFlow flow = sectionFlow(j, m, at, mu, inflow);
  const aero::FlowAngles angles = aero::flowAngles(flow);
  const double mach = scaling_.tip_mach * angles.speed;
  aero::SectionCoefficients c = aero::quasiSteadyCoefficients(angles, mach, rotor_.airfoil);
  if (memory) {
    if (const auto input = inputOf(angles, at.pitch_rate + m.sd(5))) {
      aero::IndicialState state = *memory;
      state.input = *input;
      // The hand-over from the dynamic coefficients to the model's static ones (its steady state
      // at this input: the Kirchhoff curve) at large angles (analysis_settings.hpp). Where
      // u_t <= 0 the march resets the memory (unsteady_section.hpp) and the static coefficients
      // apply alone: they, not the quasi-steady ones, meet the reverse-flow loads continuously
      // at 90 deg, where both fade out (docs/aerodynamics.md, "Continuous at u_t = 0").
      const double w = aero::bypassesMemory(flow, angles) ? 0.0 : indicialWeight(angles);
      if (w == 1.0) {
        c = indicial_->coefficients(state).section;  // most sections: no static ones to compute
      } else {
        c = indicial_->coefficients(indicial_->steadyState(*input)).section;
        if (w > 0.0) {
          const aero::SectionCoefficients dynamic = indicial_->coefficients(state).section;
          c.cl += w * (dynamic.cl - c.cl);
          c.cd += w * (dynamic.cd - c.cd);
          c.cm += w * (dynamic.cm - c.cm);
        }
      }
    }
  }
  if (inflow.tip_loss.size() != stations_.size())
    throw std::logic_error("BladeAirloads::sectionLoads: a StationInflow without tip loss");
  c.cl *= inflow.tip_loss[j];
  return aero::resolveSectionLoads(flow, angles, c, scaling_);
}

aero::MemoryStep BladeAirloads::advanceMemory(std::size_t j, const StationMotion& m,
                                              const Azimuth& at, double mu,
                                              const StationInflow& inflow, double dpsi,
                                              aero::IndicialState& memory) const {
  const aero::SectionFlow flow = sectionFlow(j, m, at, mu, inflow);
  return aero::advanceSectionMemory(*indicial_, scaling_, flow, aero::flowAngles(flow),
                                    at.pitch_rate + m.sd(5), dpsi, memory,
                                    aero::SeparationLag::kDeferred);
}

StationLoad BladeAirloads::stationLoad(std::size_t j, const StationMotion& m, const Azimuth& at,
                                       double mu, const StationInflow& inflow,
                                       const aero::IndicialState* memory) const {
  const aero::SectionLoads l = sectionLoads(j, m, at, mu, inflow, memory);
  StationLoad g;
  g << -m.s(3) * l.in_plane - m.s(4) * l.out_of_plane, l.in_plane, l.out_of_plane, 0.0, 0.0,
      l.moment;
  return g;
}

}  // namespace rotorstudio::aeroelastic
