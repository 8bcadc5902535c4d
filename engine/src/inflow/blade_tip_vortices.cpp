#include "rotorstudio/inflow/blade_tip_vortices.hpp"

#include <string>

#include "rotorstudio/input_error.hpp"

namespace rotorstudio::inflow {

std::vector<BladeTipVortex> bladeTipVortices(const TipVortexGeometry& geometry, int blades) {
  std::vector<BladeTipVortex> out;
  if (geometry.empty())
    return out;
  if (blades < 1 || geometry.azimuths % blades != 0) {
    throw InputError("free wake", "blades",
                     std::to_string(blades) + " blades do not divide the wake's " +
                         std::to_string(geometry.azimuths) + " azimuths");
  }
  for (int k = 0; k < blades; ++k) {
    const int i = k * geometry.azimuths / blades;
    BladeTipVortex vortex;
    for (int j = 0; j < geometry.nodes; ++j) {
      vortex.markers.push_back(geometry.marker(i, j));
      vortex.far.push_back(j >= geometry.free_nodes);
    }
    out.push_back(std::move(vortex));
  }
  return out;
}

}  // namespace rotorstudio::inflow
