#pragma once
// The far wake of a rotor smeared into a semi-infinite cylinder of tangential vorticity: Nb
// helical vortices of circulation Gamma and pitch h (axial distance per revolution) become, far
// from any one of them, a sheet of tangential vorticity gamma = Nb Gamma / h per unit length.
//
// A cylinder of radius a starts on the circle of radius a about `start`, normal to `axis`, and
// extends to infinity along `axis`. Its vorticity is right-handed about the axis for gamma > 0, so
// that inside it the flow runs along the axis: gamma inside, zero outside, far from the start (as
// a long solenoid), gamma / 2 on the start disk's centre. Closed form (Branlard & Gaunaa 2015,
// "Cylindrical vortex wake model: right cylinder", Wind Energy 18(11), eqs. 7-8), in the
// cylinder's frame, with s the distance into the cylinder along the axis and r the distance from
// it, per unit gamma:
//   u_r = -(1 / 2 pi) sqrt(a / r) [(2 - m) / k K(m) - 2 / k E(m)],
//   u_s = 1/2 [T1 + s k / (2 pi sqrt(r a)) (K(m) + (a - r) / (a + r) Pi(m0 | m))],
//   m = k^2 = 4 r a / ((a + r)^2 + s^2 + eps^2),   m0 = 4 r a / ((a + r)^2 + eps^2),
//   T1 = 1/2 [1 + (a - r) sqrt(1 + eps^2 / (a + r)^2) / sqrt((a - r)^2 + eps^2)],
// K, E, Pi the complete elliptic integrals of the first, second and third kind (parameter m;
// Pi(n | m) with 1 - n sin^2 in the denominator). eps = 0 is the exact sheet: T1 is 1 inside,
// 0 outside, and the velocity is singular on the start circle (u_r logarithmically) and jumps by
// gamma across the sheet. eps > 0 smooths both over about eps: the smeared sheet only stands for
// the discrete helices beyond about their spacing h / Nb, which is what eps is meant to be.
#include <Eigen/Core>

namespace rotorstudio::inflow {

struct VortexCylinder {
  Eigen::Vector3d start = Eigen::Vector3d::Zero();  // centre of the start circle
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // unit vector into the cylinder
  double radius = 1.0;                              // a > 0
  double smoothing = 0.0;                           // eps >= 0 (above)
};

// The velocity the cylinder induces at `point` per unit tangential vorticity gamma (above).
// Finite everywhere for eps > 0; with eps = 0, zero radial velocity is returned on the start
// circle itself (where it is singular) and the mean of the two sides on the sheet; within about
// 1e-5 a of the exact sheet, Pi(m0 | m) with 1 - m0 below 1e-10 costs digits (1e-2 at 1e-7 a).
Eigen::Vector3d cylinderVelocity(const VortexCylinder& cylinder, const Eigen::Vector3d& point);

}  // namespace rotorstudio::inflow
