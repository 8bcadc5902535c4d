#include "rotorstudio/loads/vibratory_loads.hpp"

#include <cmath>
#include <stdexcept>

namespace rotorstudio::loads {

std::vector<double> component(const std::vector<LoadVector>& history, std::size_t index) {
  std::vector<double> out;
  out.reserve(history.size());
  for (const auto& l : history)
    out.push_back(l[index]);
  return out;
}

VibratoryLoads vibratoryLoads(const std::vector<LoadVector>& fixed, int blades) {
  VibratoryLoads v;
  for (std::size_t i = 0; i < 6; ++i) {
    const auto signal = component(fixed, i);
    v.steady[i] = mean(signal);
    v.harmonic[i] = harmonic(signal, blades);
    v.amplitude[i] = v.harmonic[i].amplitude();
  }
  v.thrust = v.steady[kFz];
  v.torque = std::abs(v.steady[kMz]);
  if (!(std::abs(v.thrust) > 0.0) || !(v.torque > 0.0)) {
    throw std::runtime_error("vibratory loads: zero steady thrust or torque, cannot normalise");
  }
  for (std::size_t i = 0; i < 3; ++i)
    v.normalized[i] = v.amplitude[i] / std::abs(v.thrust);
  for (std::size_t i = 3; i < 6; ++i)
    v.normalized[i] = v.amplitude[i] / v.torque;
  return v;
}

}  // namespace rotorstudio::loads
