#pragma once
// Vibratory hub loads (docs/model.md section 7; Murugan & Ganguli section 5): the Nb/rev cosine and
// sine components of the six fixed-frame hub loads, their amplitudes, and the amplitudes
// normalised as in the paper: forces by the steady thrust, moments by the steady rotor torque
// (|mean Mz|) of the same trimmed design.
#include <vector>

#include "rotorstudio/loads/harmonics.hpp"
#include "rotorstudio/loads/load_vector.hpp"

namespace rotorstudio::loads {

struct VibratoryLoads {
  LoadVector steady{};               // mean of each fixed-frame component
  std::array<Harmonic, 6> harmonic;  // Nb/rev components
  LoadVector amplitude{};
  LoadVector normalized{};
  double thrust = 0.0;  // steady Fz
  double torque = 0.0;  // |steady Mz|
};

// From fixed-frame hub loads at N equally spaced azimuths (N > 2 Nb). Throws
// std::invalid_argument for too few samples and std::runtime_error when the steady thrust or
// torque is zero (the normalisation is undefined).
VibratoryLoads vibratoryLoads(const std::vector<LoadVector>& fixed, int blades);

// One component of a load history, for harmonic analysis or plotting.
std::vector<double> component(const std::vector<LoadVector>& history, std::size_t index);

}  // namespace rotorstudio::loads
