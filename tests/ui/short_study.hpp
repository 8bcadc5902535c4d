#pragma once
// A study short enough for UI tests: case II with quasi-steady aerodynamics and linear inflow,
// EIy and EIz active (GJ and mass fixed), two engine threads.
#include "rotorstudio/resources.hpp"
#include "rotorstudio/study/study_file.hpp"

namespace rotorstudio::ui::testing {

inline study::StudySpec shortStudy(int population, int generations) {
  study::StudySpec s = study::presetStudy(2, resources::find);
  s.rotor.analysis.aerodynamics = model::Aerodynamics::QuasiSteady;
  s.rotor.analysis.inflow = model::InflowKind::Linear;
  s.ga.population = population;
  s.ga.generations = generations;
  s.variables[2].active = false;
  s.variables[3].active = false;
  s.threads = 2;
  return s;
}

// The short study's rotor with a third station at x = 0.5 (the shipped blade has two, at 0 and 1),
// so that tests can edit and remove a station between the ends.
inline model::RotorSpec threeStationRotor() {
  model::RotorSpec r = shortStudy(4, 1).rotor;
  r.sections.insert(r.sections.begin() + 1,
                    model::SectionProperties::lerp(r.sections[0], r.sections[1], 0.5));
  return r;
}

}  // namespace rotorstudio::ui::testing
