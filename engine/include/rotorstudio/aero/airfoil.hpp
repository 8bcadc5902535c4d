#pragma once
// Airfoil: the parametric section model of a rotor file's `airfoil` key (docs/interfaces.md).
// Angles are stored in radians; the rotor file gives them in degrees.

namespace rotorstudio::aero {

struct Airfoil {
  double lift_slope = 6.283185307179586;  // c_l,alpha per rad, incompressible
  double cd0 = 0.01;                      // c_d = cd0 + cd2 alpha^2 (alpha in rad)
  double cd2 = 0.2;
  double cm0 = 0.0;                    // pitching moment about the aerodynamic centre
  double alpha1 = 0.2617993877991494;  // Kirchhoff break angle (rad), f(alpha1) = 0.7
  double s1 = 0.05235987755982988;     // Kirchhoff fit below alpha1 (rad)
  double s2 = 0.04014257279586958;     // Kirchhoff fit above alpha1 (rad)
};

}  // namespace rotorstudio::aero
