#pragma once
// RotorSpec: everything that defines a rotor and its flight condition, as a rotor file
// (`rotorstudio.rotor/1`, docs/interfaces.md) holds it. Angles are radians here (degrees in the
// file); blade properties are nondimensional (docs/model.md section 1).
#include <string>
#include <vector>

#include "rotorstudio/aero/airfoil.hpp"
#include "rotorstudio/model/analysis_settings.hpp"
#include "rotorstudio/model/flight_condition.hpp"
#include "rotorstudio/model/root_condition.hpp"
#include "rotorstudio/model/section_properties.hpp"

namespace rotorstudio::model {

struct RotorSpec {
  std::string name;
  int blades = 4;
  double radius_m = 4.94;
  double omega_rad_s = 40.1;
  double reference_mass_kg_per_m = 6.46;  // m0
  double lock_number = 5.2;
  double solidity = 0.07;
  double chord_over_radius = 0.055;
  double precone = 0.0;      // rad
  double pretwist = 0.0;     // rad, linear from root (0) to tip: theta_tw(x) = pretwist * x
  double root_cutout = 0.2;  // aerodynamic root cut-out r/R
  RootCondition root;
  aero::Airfoil airfoil;
  std::vector<SectionProperties> sections;  // x increasing from 0 to 1
  FlightCondition flight;
  AnalysisSettings analysis;

  // The blade properties at station x (linear between stations; x clamped to [0, 1]).
  SectionProperties sectionAt(double x) const;
  // Pretwist angle at station x (rad).
  double twistAt(double x) const { return pretwist * x; }
};

}  // namespace rotorstudio::model
