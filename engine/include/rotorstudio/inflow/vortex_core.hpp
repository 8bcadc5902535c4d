#pragma once
// Vortex core models for the free wake (docs/model.md section 6), nondimensional: lengths by R,
// time (wake age) by 1/Omega, so a wake age zeta is in radians of rotor azimuth, circulation by
// Omega R^2 and kinematic viscosity by Omega R^2 (nu_model = nu / (Omega R^2)).
//
// Vatistas et al. (1991), "A simpler model for concentrated vortices", Exp. Fluids 11: the swirl
// velocity at distance h from the axis of a vortex of circulation Gamma and core radius r_c is
//   V_theta(h) = Gamma h / (2 pi (r_c^(2n) + h^(2n))^(1/n)),
// i.e. the potential value Gamma / (2 pi h) times the core factor
//   K_n(h) = h^2 / (r_c^(2n) + h^(2n))^(1/n)   (in [0, 1]; K_n(r_c) = 2^(-1/n)).
// n = 1 is the Scully (Kaufmann) core, n = 2 the one Bagai & Leishman and the free wake here use,
// n -> infinity the Rankine core.
//
// Viscous core growth (Squire 1965, the Lamb-Oseen form with turbulent viscosity; Leishman,
// Principles of Helicopter Aerodynamics, 2nd ed. 2006, ch. 10):
//   r_c(zeta) = sqrt(r_c0^2 + 4 alpha_L delta nu zeta),   alpha_L = 1.25643,
// with delta the turbulent (eddy) viscosity factor, nu = nu_model above and zeta the wake age in
// radians (dimensional form: r_c^2 = r_c0^2 + 4 alpha_L delta nu zeta / Omega).
#include <cmath>
#include <numbers>

namespace rotorstudio::inflow {

// Oseen's constant of the Lamb-Oseen vortex, the root of 1 + 2 alpha = exp(alpha).
inline constexpr double kOseenAlpha = 1.25643;

// Air at sea level (ISA, 15 deg C), m^2/s.
inline constexpr double kAirKinematicViscosity = 1.461e-5;

// nu / (Omega R^2): the kinematic viscosity in model units.
inline double modelViscosity(double nu_m2_per_s, double omega_rad_per_s, double radius_m) {
  return nu_m2_per_s / (omega_rad_per_s * radius_m * radius_m);
}

// K_n(h) above for h >= 0, r_c >= 0, n > 0 (not checked). Evaluated in a scaled form that
// neither overflows nor underflows for large n. Conventions at the singular points: r_c = 0
// gives 1 for h > 0 (the potential vortex); h = 0 gives 0.
inline double vatistasFactor(double h, double core_radius, double n) {
  if (!(h > 0.0))
    return 0.0;
  if (!(core_radius > 0.0))
    return 1.0;
  if (h >= core_radius) {
    // (1 + (r_c/h)^(2n))^(-1/n)
    return std::pow(1.0 + std::pow(core_radius / h, 2.0 * n), -1.0 / n);
  }
  // (h/r_c)^2 ((h/r_c)^(2n) + 1)^(-1/n)
  const double s = h / core_radius;
  return s * s * std::pow(std::pow(s, 2.0 * n) + 1.0, -1.0 / n);
}

// V_theta(h) above (same conventions: 0 on the axis, finite everywhere for r_c > 0).
inline double vatistasSwirl(double circulation, double h, double core_radius, double n) {
  if (!(h > 0.0))
    return 0.0;
  return circulation / (2.0 * std::numbers::pi * h) * vatistasFactor(h, core_radius, n);
}

// r_c(zeta) above, for r_c0 >= 0, delta >= 0, nu >= 0 and zeta >= 0 (negative ages clamp to 0).
inline double coreRadius(double initial_radius, double delta, double nu, double age) {
  const double zeta = age > 0.0 ? age : 0.0;
  return std::sqrt(initial_radius * initial_radius + 4.0 * kOseenAlpha * delta * nu * zeta);
}

}  // namespace rotorstudio::inflow
