#pragma once
// Quasi-steady attached-flow section aerodynamics (docs/model.md section 5 (a); Johnson 1980,
// ch. 5; Leishman 2006, ch. 3):
//   c_l = a_eff alpha_a,  a_eff = lift_slope / sqrt(1 - M^2)  (Prandtl-Glauert, M capped at 0.9)
//   c_d = cd0 + cd2 alpha_a^2,  c_m = cm0,
// with alpha_a = FlowAngles::airfoil_alpha. No stall: this is the linear attached-flow model.
//
// Reverse flow (|alpha| > pi/2, e.g. u_t < 0 on the retreating side): the section is treated as
// a symmetric airfoil flying trailing edge first. alpha_a is measured from the trailing edge, so
// the same c_l and c_d apply and resolve_section_loads turns lift and drag with the relative wind
// (reversed lift, drag opposing the motion). The lift then acts at the three-quarter chord (the
// aerodynamic centre for reversed flow) and camber acts in the opposite sense, so
// c_m = -cm0 + c_l / 2 about the quarter chord. Where |alpha| crosses pi/2 (the wind
// perpendicular to the chord) forward and reverse flow meet; to keep the airloads continuous
// there (a jump breaks the convergence of the periodic response solvers), c_l and cm0 fade
// smoothly (C1 smoothstep, attachedFlowFade) from their attached values at |alpha_a| = 60 deg to
// zero at 90 deg, as a flat plate's lift does. Below 60 deg the model is the linear one.
#include "rotorstudio/aero/airfoil.hpp"
#include "rotorstudio/aero/section_loads.hpp"

namespace rotorstudio::aero {

// 1 for |a| <= start, 0 for |a| >= end, the C1 smoothstep 1 - t^2 (3 - 2 t) between
// (t = (|a| - start) / (end - start)); requires start < end.
double smoothFade(double a, double start, double end);

// smoothFade(airfoil_alpha, pi/3, pi/2).
double attachedFlowFade(double airfoil_alpha);

SectionCoefficients quasiSteadyCoefficients(const FlowAngles& angles, double mach,
                                            const Airfoil& airfoil);

// Loads per unit span (model units, see section_loads.hpp); the local Mach number is
// scaling.tip_mach * U.
SectionLoads quasiSteadyLoads(const SectionFlow& flow, const Airfoil& airfoil,
                              const SectionScaling& scaling);

}  // namespace rotorstudio::aero
