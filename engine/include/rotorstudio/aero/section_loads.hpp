#pragma once
// Section coefficients resolved into loads per unit span in model units (docs/model.md section 1).
//
// Scaling: with the Lock number gamma = rho a c R^4 / I_b and I_b = m0 R^3 / 3, the dynamic
// pressure times chord is (gamma / (6 a)) U^2 in units of m0 Omega^2 R (force per length), so
//   lift = (gamma / (6 a)) U^2 c_l,   drag = (gamma / (6 a)) U^2 c_d     [m0 Omega^2 R]
//   moment = (gamma / (6 a)) U^2 (c/R) c_m                                [m0 Omega^2 R^2]
// where a is the lift slope that defines gamma (SectionScaling::lock_lift_slope), an input
// independent of the airfoil's lift slope used in c_l (docs/model.md section 1).
//
// Directions (blade frame, y toward the leading edge, z up; SectionFlow conventions): drag acts
// along the relative wind, lift perpendicular to it, positive up for forward flow at alpha > 0:
//   out_of_plane (along z) = (gamma/(6a)) U (c_l u_t - c_d u_p)
//   in_plane     (along y) = -(gamma/(6a)) U (c_l u_p + c_d u_t)
// moment is the nose-up pitching moment about the quarter chord (the pitch axis). All are
// finite for U = 0 (they vanish). In reverse flow the same formulas reverse lift and drag.
#include <string>

#include "rotorstudio/aero/section_flow.hpp"

namespace rotorstudio::aero {

struct SectionScaling {
  double lock_number = 5.2;                    // gamma
  double lock_lift_slope = 6.283185307179586;  // a in gamma / (6 a), per rad
  double chord = 0.055;                        // c / R
  double tip_mach = 0.6;                       // Omega R / speed of sound
  // Throws InputError(source, field, problem) unless gamma, a and chord are positive and the
  // tip Mach number is in [0, 1).
  void validate(const std::string& source = "section scaling") const;
};

struct SectionCoefficients {
  double cl = 0.0;
  double cd = 0.0;
  double cm = 0.0;  // about the quarter chord, nose up
};

struct SectionLoads {
  double lift = 0.0;          // m0 Omega^2 R, perpendicular to the relative wind
  double drag = 0.0;          // m0 Omega^2 R, along the relative wind
  double moment = 0.0;        // m0 Omega^2 R^2, nose up about the quarter chord
  double out_of_plane = 0.0;  // m0 Omega^2 R, blade z (up)
  double in_plane = 0.0;      // m0 Omega^2 R, blade y (toward the leading edge)
  // Bound circulation Gamma = (c/R) U c_l / 2 (Kutta-Joukowski), in units of Omega R^2: the
  // lift per span is rho U Gamma, and out_of_plane / u_t = (gamma/(6a)) U c_l whatever the sign
  // of u_t, so this is the circulation a wake model needs in reverse flow too.
  double circulation = 0.0;
  SectionCoefficients coefficients;
  double alpha = 0.0;  // FlowAngles::airfoil_alpha used for the coefficients, rad
  double mach = 0.0;   // local Mach number tip_mach * U (not capped)
  bool reversed = false;
};

// Resolves coefficients at the given flow into loads (formulas above).
SectionLoads resolveSectionLoads(const SectionFlow& flow, const FlowAngles& angles,
                                 const SectionCoefficients& coefficients,
                                 const SectionScaling& scaling);

}  // namespace rotorstudio::aero
