#pragma once
// The short study (short_study.hpp) on a coarse model: 8 time elements, 10 aerodynamic stations,
// 6 modes (as tests/support/coarse_rotor_json.hpp makes the shipped rotor), so that a flight sweep
// point evaluates in a fraction of a second.
#include "short_study.hpp"

namespace rotorstudio::ui::testing {

inline study::StudySpec coarseStudy() {
  study::StudySpec s = shortStudy(4, 1);
  s.rotor.analysis.time_elements = 8;
  s.rotor.analysis.aero_stations = 10;
  s.rotor.analysis.modes = 6;
  return s;
}

}  // namespace rotorstudio::ui::testing
