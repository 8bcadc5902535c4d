#pragma once
// Rotors built in code for the structural tests: the shipped baseline, and idealised uniform
// blades for the closed-form oracles of docs/validation.md.
#include <fstream>
#include <sstream>
#include <string>

#include "rotorstudio/model/rotor_file.hpp"

namespace rotorstudio::test {

inline std::string sourcePath(const std::string& relative) {
  return std::string(ROTORSTUDIO_SOURCE_DIR) + "/" + relative;
}

inline model::RotorSpec baselineRotor() {
  return model::readRotorFile(sourcePath("resources/rotors/bo105-like.rotor.json"));
}

// A uniform, untwisted, unconed blade with the given nondimensional properties.
inline model::RotorSpec uniformBlade(double EIy, double EIz, double GJ, double EA, double km2,
                                     int elements) {
  model::RotorSpec r = baselineRotor();
  r.precone = 0.0;
  r.pretwist = 0.0;
  r.analysis.elements = elements;
  for (auto& s : r.sections) {
    s.EIy = EIy;
    s.EIz = EIz;
    s.GJ = GJ;
    s.EA = EA;
    s.mass = 1.0;
    s.km1 = 0.0;
    s.km2 = km2;
    s.cg_offset = 0.0;
    s.tension_offset = 0.0;
  }
  return r;
}

}  // namespace rotorstudio::test
