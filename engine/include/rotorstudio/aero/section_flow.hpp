#pragma once
// The flow seen by a blade section and the angles derived from it.
//
// Sign conventions (blade frame of docs/model.md section 1: y toward the leading edge, z up):
// - u_t: tangential velocity, positive when the air meets the leading edge first (U_T = x +
//   mu sin psi + ... for a forward-flying rotor). Nondimensional (by Omega R).
// - u_p: perpendicular velocity, positive when the air passes DOWN through the disk, like the
//   inflow lambda (U_P = lambda + x beta' + ...). Nondimensional (by Omega R).
// - theta: section pitch angle, nose up, rad (collective + twist + cyclic + elastic twist).
// Angle of attack alpha = theta - atan2(u_p, u_t): a down-flow (u_p > 0) reduces it.

namespace rotorstudio::aero {

struct SectionFlow {
  double u_t = 0.0;
  double u_p = 0.0;
  double theta = 0.0;
};

struct FlowAngles {
  double speed = 0.0;         // U = sqrt(u_t^2 + u_p^2), nondimensional
  double inflow_angle = 0.0;  // phi = atan2(u_p, u_t), rad in (-pi, pi]; atan2(0, 0) = 0
  double alpha = 0.0;         // geometric angle of attack theta - phi, wrapped to (-pi, pi]
  // Reverse flow: the relative wind meets the trailing edge first, |alpha| > pi/2 (for zero
  // pitch exactly u_t < 0). The section then acts as an airfoil flying backwards.
  bool reversed = false;
  // The angle between the chord and the relative wind measured from whichever edge the wind
  // meets first: alpha for forward flow, alpha - pi sign(alpha) in reverse flow; in [-pi/2, pi/2].
  // Coefficients are functions of this angle.
  double airfoil_alpha = 0.0;
};

// All outputs finite for finite inputs, including u_t = u_p = 0.
FlowAngles flowAngles(const SectionFlow& flow);

}  // namespace rotorstudio::aero
