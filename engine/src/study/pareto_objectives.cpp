#include "rotorstudio/study/pareto_objectives.hpp"

#include <stdexcept>

#include "rotorstudio/optim/objectives.hpp"

namespace rotorstudio::study {

namespace {
constexpr std::size_t kEuclidean = 6, kMinMax = 7, kMass = 8;
}  // namespace

std::vector<double> paretoObjectives(const DesignResult& r, const ObjectiveSpec& objective,
                                     const DesignResult& baseline) {
  if (!r.converged)
    return std::vector<double>(objective.pareto.size(), kFailedObjective);
  std::vector<double> out;
  out.reserve(objective.pareto.size());
  for (const std::size_t name : objective.pareto) {
    if (name < 6) {
      if (!(baseline.normalized[name] > 0.0))
        throw std::invalid_argument("objective: baseline loads must be positive");
      out.push_back(r.normalized[name] / baseline.normalized[name]);
    } else if (name == kEuclidean) {
      const double reference = optim::euclideanObjective(baseline.normalized);
      if (!(reference > 0.0))
        throw std::invalid_argument(
            "objective: the baseline's Euclidean objective must be positive");
      out.push_back(optim::euclideanObjective(r.normalized) / reference);
    } else if (name == kMinMax) {
      out.push_back(optim::minMaxObjective(r.normalized, baseline.normalized));
    } else if (name == kMass) {
      out.push_back(r.design.mass / baseline.design.mass);
    } else {
      throw std::invalid_argument("objective: unknown pareto objective");
    }
  }
  return out;
}

std::string paretoObjectiveLabel(std::size_t name) {
  const std::string base = kParetoObjectiveNames.at(name);
  return name < 6 ? base + " 4/rev / baseline" : base + " / baseline";
}

}  // namespace rotorstudio::study
