#include "rotorstudio/loads/harmonics.hpp"

#include <numbers>
#include <numeric>
#include <stdexcept>

namespace rotorstudio::loads {

double mean(const std::vector<double>& samples) {
  if (samples.empty())
    throw std::invalid_argument("mean: no samples");
  return std::accumulate(samples.begin(), samples.end(), 0.0) / static_cast<double>(samples.size());
}

Harmonic harmonic(const std::vector<double>& samples, int n) {
  const auto count = static_cast<double>(samples.size());
  if (n < 1 || 2.0 * n >= count)
    throw std::invalid_argument("harmonic: needs 1 <= n < N/2");
  Harmonic h;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const double psi = 2.0 * std::numbers::pi * static_cast<double>(i) / count;
    h.cos += samples[i] * std::cos(n * psi);
    h.sin += samples[i] * std::sin(n * psi);
  }
  h.cos *= 2.0 / count;
  h.sin *= 2.0 / count;
  return h;
}

}  // namespace rotorstudio::loads
