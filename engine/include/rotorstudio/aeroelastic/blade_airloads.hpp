#pragma once
// BladeAirloads: blade-element airloads along the deformed, moving blade (docs/model.md section 5),
// strip theory at Gauss points over the aerodynamic span [root cut-out, 1]: a composite rule of
// root points inboard of analysis.aero_root_segment_end (the reverse-flow region) and outer points
// outboard, their counts model::airloadStations (analysis.aero_root_stations and aero_stations,
// or with the free wake analysis.free_wake's own; analysis_settings.hpp).
//
// Velocities (model units, rotating preconed blade frame, Omega = (sin beta_p, 0, cos beta_p)):
// with the air moving at (mu, 0, -lambda) in hub axes (mu in the disk plane, lambda positive
// down) and W the air velocity relative to the elastic-axis point r = (x + u, v, w),
//   W_x = mu cos psi cos beta_p - lambda sin beta_p - u' + v cos beta_p,
//   U_T = mu sin psi + v' + (x + u) cos beta_p - w sin beta_p + v_x W_x,
//   U_P = lambda cos beta_p + mu cos psi sin beta_p + w' + v sin beta_p + w_x W_x,
// (primes: d/dpsi of displacements; v_x, w_x: slopes), i.e. the tangential and normal
// components in the section frame tilted by the slopes (Johnson 1980, ch. 12; UMARC). The angle
// of attack includes pitch, pretwist and elastic twist. Section loads (lift up and toward the
// leading edge, model units) act along the tilted section axes; their radial component is
// -v_x f_y - w_x f_z. The aerodynamic centre is on the elastic axis (the baseline assumption).
//
// Unsteady aerodynamics (analysis.aerodynamics = unsteady, Leishman-Beddoes with Kirchhoff
// separation, indicial_model.hpp): the section's memory (deficiency functions, impulsive loads,
// lagged separation point) is supplied by the caller as an IndicialState and the coefficients are
// those of the current angle of attack with that memory, c = c_static + w (c_dynamic - c_static):
// c_static the model's coefficients at its steady state for the same input (the Kirchhoff curve),
// w going from 1 to 0 as the airfoil angle goes from analysis.indicial_fade_start to
// indicial_fade_end (the attached-flow indicial theory does not hold at large angles, and without
// the hand-over the loads change so steeply near reverse flow that neither the spanwise
// quadrature nor the time mesh converges; docs/aerodynamics.md).
// In reverse flow the quasi-steady reverse-flow coefficients apply (unsteady_section.hpp).
// Without memory the loads are quasi-steady.
#include <Eigen/Core>

#include <optional>
#include <vector>

#include "rotorstudio/aero/indicial_model.hpp"
#include "rotorstudio/aero/section_flow.hpp"
#include "rotorstudio/aero/section_loads.hpp"
#include "rotorstudio/aeroelastic/operating_point.hpp"
#include "rotorstudio/inflow/inflow_model.hpp"
#include "rotorstudio/model/rotor_spec.hpp"

namespace rotorstudio::aeroelastic {

// The standard speed of sound at sea level (m/s), for the tip Mach number Omega R / a.
inline constexpr double kSpeedOfSound = 340.29;

// One aerodynamic station: the point variables [u, v, w, v', w', phi] and their rates.
struct StationMotion {
  Eigen::Matrix<double, 6, 1> s, sd;
};

// The distributed load at a station in the blade frame: [f_x, f_y, f_z, 0, 0, m_phi], ready to be
// multiplied by the station's point map (generalised forces of [u, v, w, v', w', phi]).
using StationLoad = Eigen::Matrix<double, 6, 1>;

// What the inflow model gives every station at one azimuth: the inflow ratio lambda and the
// lift factor of Prandtl's tip loss (1 where it does not apply), per station of BladeAirloads.
// Computed once per azimuth (BladeAirloads::stationInflow) for all stations and all the perturbed
// motions of a tangent, instead of once per station and call.
struct StationInflow {
  std::vector<double> lambda, tip_loss;
};

// What a StationInflow is for: the section loads need the tip loss; the indicial memory's march
// and inputs see the flow only, and leave tip_loss empty (it costs an exp and an acos per station).
enum class InflowUse { Loads, Memory };

class BladeAirloads {
 public:
  explicit BladeAirloads(const model::RotorSpec& rotor);

  const std::vector<double>& stations() const { return stations_; }
  const std::vector<double>& weights() const { return weights_; }
  const aero::SectionScaling& scaling() const { return scaling_; }

  // The inflow at every station at this azimuth, and the tip loss for InflowUse::Loads.
  StationInflow stationInflow(const Azimuth& at, const inflow::InflowModel& inflow,
                              InflowUse use = InflowUse::Loads) const;
  // The section loads at station j for the motion, azimuth (with the controls' pitch there),
  // advance ratio and the inflow at the azimuth (stationInflow);
  // `memory` is the station's unsteady state (unsteady aerodynamics), or null for quasi-steady.
  aero::SectionLoads sectionLoads(std::size_t j, const StationMotion& m, const Azimuth& at,
                                  double mu, const StationInflow& inflow,
                                  const aero::IndicialState* memory = nullptr) const;
  // The same as a generalised load vector at the station (see StationLoad).
  StationLoad stationLoad(std::size_t j, const StationMotion& m, const Azimuth& at, double mu,
                          const StationInflow& inflow,
                          const aero::IndicialState* memory = nullptr) const;
  // Advances a station's unsteady state over dpsi to the motion at the azimuth (recursive indicial
  // update; reset to the steady state in reverse flow) and returns the step's gains
  // (aero::advanceSectionMemory). The separation point is left for the caller to lag
  // (aero::SeparationLag::kDeferred; indicial()->lagSeparation). Requires unsteady aerodynamics.
  aero::MemoryStep advanceMemory(std::size_t j, const StationMotion& m, const Azimuth& at,
                                 double mu, const StationInflow& inflow, double dpsi,
                                 aero::IndicialState& memory) const;
  bool unsteady() const { return indicial_.has_value(); }
  // The indicial model of unsteady aerodynamics, or null.
  const aero::IndicialModel* indicial() const { return indicial_ ? &*indicial_ : nullptr; }
  // The input sectionLoads gives the indicial model's memory at station j, or nullopt where the
  // memory has no share (quasi-steady aerodynamics, reverse flow, u_t <= 0: the march resets it
  // there and the loads are the static ones).
  std::optional<aero::IndicialInput> indicialInput(std::size_t j, const StationMotion& m,
                                                   const Azimuth& at, double mu,
                                                   const StationInflow& inflow) const;
  // The section flow (U_T, U_P, pitch) at station j.
  aero::SectionFlow sectionFlow(std::size_t j, const StationMotion& m, const Azimuth& at, double mu,
                                const StationInflow& inflow) const;

 private:
  // Appends the Gauss-Legendre rule of `points` points on [from, to] to the stations.
  void addGaussSegment(double from, double to, int points);
  // The dynamic (memory) part's share of the unsteady coefficients at these flow angles (1 below
  // analysis.indicial_fade_start, 0 beyond indicial_fade_end).
  double indicialWeight(const aero::FlowAngles& angles) const;
  // The indicial input of a flow with pitch rate d theta / d psi: nullopt without an indicial
  // model, in reverse flow or without any flow; unlike indicialInput, given where u_t <= 0 (for
  // the static coefficients there).
  std::optional<aero::IndicialInput> inputOf(const aero::FlowAngles& angles,
                                             double pitch_rate) const;

  model::RotorSpec rotor_;
  aero::SectionScaling scaling_;
  std::optional<aero::IndicialModel> indicial_;
  std::vector<double> stations_, weights_;
  double cos_precone_, sin_precone_;
};

}  // namespace rotorstudio::aeroelastic
