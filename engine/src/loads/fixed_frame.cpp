#include "rotorstudio/loads/fixed_frame.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace rotorstudio::loads {

std::vector<LoadVector> fixedFrameLoads(const std::vector<LoadVector>& rotating, int blades) {
  const std::size_t n = rotating.size();
  if (blades < 1 || n == 0 || n % static_cast<std::size_t>(blades) != 0) {
    throw std::invalid_argument(
        "fixedFrameLoads: the azimuth count must be a multiple of the blade count");
  }
  const std::size_t shift = n / static_cast<std::size_t>(blades);
  std::vector<LoadVector> fixed(n, LoadVector{});
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < static_cast<std::size_t>(blades); ++k) {
      const std::size_t j = (i + k * shift) % n;
      const double psi = 2.0 * std::numbers::pi * static_cast<double>(j) / static_cast<double>(n);
      const double c = std::cos(psi), s = std::sin(psi);
      const LoadVector& f = rotating[j];
      for (std::size_t base : {std::size_t{0}, std::size_t{3}}) {  // forces, then moments
        fixed[i][base] += f[base] * c - f[base + 1] * s;
        fixed[i][base + 1] += f[base] * s + f[base + 1] * c;
        fixed[i][base + 2] += f[base + 2];
      }
    }
  }
  return fixed;
}

}  // namespace rotorstudio::loads
