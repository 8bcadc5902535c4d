#pragma once
// The blade-to-hub transform (docs/model.md section 7; Johnson, Helicopter Theory, ch. 12): the
// root loads of one blade in the rotating hub-plane frame (radial out, tangential in the direction
// of rotation, vertical up), sampled at N equally spaced azimuths psi_i = 2 pi i / N, give the
// fixed-frame hub loads of Nb identical blades in steady periodic motion, blade k seeing at psi
// what blade 0 saw at psi + 2 pi k / Nb:
//   F_x = sum_k f_r cos psi_k - f_t sin psi_k,  F_y = sum_k f_r sin psi_k + f_t cos psi_k,
//   F_z = sum_k f_z   (moments alike),
// with x aft, y to starboard, z up (psi = 0 downstream, rotation counter-clockwise from above).
#include <vector>

#include "rotorstudio/loads/load_vector.hpp"

namespace rotorstudio::loads {

// Throws std::invalid_argument unless N is a positive multiple of `blades`.
std::vector<LoadVector> fixedFrameLoads(const std::vector<LoadVector>& rotating, int blades);

}  // namespace rotorstudio::loads
