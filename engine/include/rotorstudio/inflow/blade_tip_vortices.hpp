#pragma once
// The tip vortices of every blade at one instant, from the reference blade's converged geometry
// (TipVortexGeometry, the markers `evaluate --wake-geometry` writes): at the instant the reference
// blade (blade 0) is at psi = 0, blade k sits at psi = 2 pi k / Nb, and its tip vortex is the
// reference blade's at wake time i = k N_psi / Nb, every age from the blade (age 0, at its tip)
// to the wake's end. Positions in the hub frame of free_wake.hpp (R; x aft, y to starboard, z up).
#include <Eigen/Core>

#include <vector>

#include "rotorstudio/inflow/free_wake.hpp"

namespace rotorstudio::inflow {

struct BladeTipVortex {
  std::vector<Eigen::Vector3d> markers;  // geometry.nodes of them, age 0 first
  std::vector<bool> far;                 // per marker: of the rigid far wake (not solved for)
};

// One per blade, blade 0 first. Throws InputError when `blades` < 1 or does not divide the
// geometry's azimuths; none for an empty geometry.
std::vector<BladeTipVortex> bladeTipVortices(const TipVortexGeometry& geometry, int blades);

}  // namespace rotorstudio::inflow
