#pragma once
// Vibration objectives of the paper (Murugan & Ganguli, section 5; docs/model.md section 8), on the
// six normalised Nb/rev hub loads f = [Fx, Fy, Fz, Mx, My, Mz]:
//   Euclidean:    J = W1 |F - F_o| + W2 |M - M_o|, F = (Fx, Fy, Fz), M = (Mx, My, Mz);
//   min-max:      J = max_i f_i / f_i,baseline;
//   weighted sum: J = sum_i w_i f_i / f_i,baseline.
#include <array>

#include "rotorstudio/loads/load_vector.hpp"

namespace rotorstudio::optim {

struct EuclideanSettings {
  double force_weight = 1.0;   // W1
  double moment_weight = 1.0;  // W2
  loads::LoadVector utopia{};  // F_o, M_o (zero by default)
};

double euclideanObjective(const loads::LoadVector& normalized, const EuclideanSettings& s = {});
// Throws std::invalid_argument when a baseline load is not positive.
double minMaxObjective(const loads::LoadVector& normalized, const loads::LoadVector& baseline);
double weightedObjective(const loads::LoadVector& normalized, const loads::LoadVector& baseline,
                         const std::array<double, 6>& weights);

}  // namespace rotorstudio::optim
