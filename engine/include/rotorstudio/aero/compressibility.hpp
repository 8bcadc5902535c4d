#pragma once
// Compressibility at a blade section: local Mach number and the Prandtl-Glauert factor on the lift
// slope (Leishman 2006, Principles of Helicopter Aerodynamics, ch. 7-8). Inline: the memory march
// asks for them at every station and sub-step.
#include <algorithm>
#include <cmath>

namespace rotorstudio::aero {

// Mach numbers above this are treated as this value: Prandtl-Glauert is singular at M = 1 and
// meaningless beyond about 0.9 (docs/model.md section 5).
inline constexpr double kMachCap = 0.9;

// Local Mach number of a section: tip_mach * speed, with speed = sqrt(U_T^2 + U_P^2) the
// nondimensional resultant velocity (1 at the tip in hover). Not capped.
inline double localMach(double tip_mach, double speed) {
  return tip_mach * speed;
}

// |mach| limited to [0, kMachCap]; a NaN gives NaN.
inline double cappedMach(double mach) {
  return std::min(std::abs(mach), kMachCap);
}

// beta^2 = 1 - M^2 with M = cappedMach(mach): in [0.19, 1].
inline double compressibilityBetaSquared(double mach) {
  const double m = cappedMach(mach);
  return 1.0 - m * m;
}

// Prandtl-Glauert factor 1 / sqrt(1 - M^2) with M = cappedMach(mach): in [1, 2.294].
inline double prandtlGlauertFactor(double mach) {
  return 1.0 / std::sqrt(compressibilityBetaSquared(mach));
}

}  // namespace rotorstudio::aero
