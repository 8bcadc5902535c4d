#include "rotorstudio/optim/pareto_front.hpp"

#include <algorithm>
#include <cmath>

#include "rotorstudio/optim/genetic_operators.hpp"

namespace rotorstudio::optim {

bool dominates(const std::vector<double>& a, const std::vector<double>& b) {
  bool better = false;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
    if (a[i] > b[i])
      return false;
    better = better || a[i] < b[i];
  }
  return better;
}

std::vector<std::size_t> nonDominatedFront(const std::vector<std::vector<double>>& points) {
  const auto finite = [](const std::vector<double>& p) {
    return !p.empty() && std::all_of(p.begin(), p.end(), isFeasibleFitness);
  };
  std::vector<std::size_t> front;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!finite(points[i]))
      continue;
    bool kept = true;
    for (std::size_t j = 0; j < points.size() && kept; ++j) {
      if (j == i || !finite(points[j]))
        continue;
      kept = !dominates(points[j], points[i]) && !(j < i && points[j] == points[i]);
    }
    if (kept)
      front.push_back(i);
  }
  std::stable_sort(front.begin(), front.end(), [&points](std::size_t a, std::size_t b) {
    return points[a] < points[b];  // lexicographic: the first objective, then the next
  });
  return front;
}

}  // namespace rotorstudio::optim
