#include "rotorstudio/optim/objectives.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rotorstudio::optim {

namespace {
double distance(const loads::LoadVector& f, const loads::LoadVector& o, std::size_t first) {
  double sum = 0.0;
  for (std::size_t i = first; i < first + 3; ++i)
    sum += (f[i] - o[i]) * (f[i] - o[i]);
  return std::sqrt(sum);
}

void checkBaseline(const loads::LoadVector& baseline) {
  for (double b : baseline) {
    if (!(b > 0.0))
      throw std::invalid_argument("objective: baseline loads must be positive");
  }
}
}  // namespace

double euclideanObjective(const loads::LoadVector& normalized, const EuclideanSettings& s) {
  return s.force_weight * distance(normalized, s.utopia, 0) +
         s.moment_weight * distance(normalized, s.utopia, 3);
}

double minMaxObjective(const loads::LoadVector& normalized, const loads::LoadVector& baseline) {
  checkBaseline(baseline);
  double worst = 0.0;
  for (std::size_t i = 0; i < 6; ++i)
    worst = std::max(worst, normalized[i] / baseline[i]);
  return worst;
}

double weightedObjective(const loads::LoadVector& normalized, const loads::LoadVector& baseline,
                         const std::array<double, 6>& weights) {
  checkBaseline(baseline);
  double sum = 0.0;
  for (std::size_t i = 0; i < 6; ++i)
    sum += weights[i] * normalized[i] / baseline[i];
  return sum;
}

}  // namespace rotorstudio::optim
