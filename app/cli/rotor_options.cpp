#include "rotor_options.hpp"

#include "rotorstudio/input_error.hpp"
#include "rotorstudio/model/design_vector.hpp"
#include "rotorstudio/model/rotor_file.hpp"
#include "rotorstudio/resources.hpp"

namespace rotorstudio::cli {

namespace {
constexpr const char* kBaselinePreset = "rotors/bo105-like.rotor.json";
}

void RotorOptions::addTo(CLI::App& command) {
  command.add_option("--rotor", rotor_file, "Rotor file (default: the BO-105-like preset)");
  command.add_option("--design", design, "Design vector EIy,EIz,GJ,mass (model units)");
}

model::RotorSpec RotorOptions::load() const {
  model::RotorSpec rotor = loadBaseline();
  if (!design.empty()) {
    rotor = model::applyDesign(rotor, model::parseDesign(design, "--design"), "--design");
  }
  return rotor;
}

model::RotorSpec RotorOptions::loadBaseline() const {
  model::RotorSpec rotor;
  if (rotor_file.empty()) {
    const auto text = resources::find(kBaselinePreset);
    if (!text)
      throw InputError(kBaselinePreset, "", "the shipped preset is missing");
    rotor = model::parseRotor(*text, std::string("preset ") + kBaselinePreset);
  } else {
    rotor = model::readRotorFile(rotor_file);
  }
  return rotor;
}

}  // namespace rotorstudio::cli
