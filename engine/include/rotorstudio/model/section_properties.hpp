#pragma once
// SectionProperties: one spanwise station of the blade (rotor file `sections[]`), in model units
// (docs/model.md section 1): stiffness by m0 Omega^2 R^4 (EA by m0 Omega^2 R^2), mass by m0,
// lengths by R. Between stations every property varies linearly.

namespace rotorstudio::model {

struct SectionProperties {
  double x = 0.0;          // station r/R, 0 at the rotation axis, 1 at the tip
  double EIy = 0.0;        // flap bending stiffness (about the chordwise axis)
  double EIz = 0.0;        // lag bending stiffness (about the normal axis)
  double GJ = 0.0;         // torsion stiffness
  double EA = 0.0;         // axial stiffness
  double mass = 0.0;       // mass per length m/m0
  double km1 = 0.0;        // mass radius of gyration normal to the chord: m km1^2 = int rho z^2
  double km2 = 0.0;        // mass radius of gyration along the chord: m km2^2 = int rho y^2
  double cg_offset = 0.0;  // centre of mass ahead of the elastic axis (toward the LE)
  double tension_offset = 0.0;  // tension axis ahead of the elastic axis

  // Linear interpolation between stations a (at t = 0) and b (at t = 1).
  static SectionProperties lerp(const SectionProperties& a, const SectionProperties& b, double t);
};

}  // namespace rotorstudio::model
