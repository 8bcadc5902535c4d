#pragma once
// The shipped rotor file on a coarse model (quasi-steady aerodynamics, 8 time elements, 10
// aerodynamic stations, 6 modes): a study of it runs in about a second, for the tests that run
// whole studies through rotorstudio-cli.
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

namespace rotorstudio::test {

inline nlohmann::json coarseShippedRotorJson() {
  std::ifstream in(std::string(ROTORSTUDIO_SOURCE_DIR) + "/resources/rotors/bo105-like.rotor.json");
  nlohmann::json rotor = nlohmann::json::parse(in);
  rotor["analysis"]["aerodynamics"] = "quasi_steady";
  rotor["analysis"]["time_elements"] = 8;
  rotor["analysis"]["aero_stations"] = 10;
  rotor["analysis"]["modes"] = 6;
  return rotor;
}

}  // namespace rotorstudio::test
