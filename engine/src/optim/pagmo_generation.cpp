#include "optim/pagmo_generation.hpp"

#include <algorithm>
#include <utility>

namespace rotorstudio::optim {

Genome UnitMap::genome(const UnitPoint& u) const {
  Genome g(u.size());
  for (std::size_t i = 0; i < u.size(); ++i)
    g[i] = bounds.lower[i] + u[i] * (bounds.upper[i] - bounds.lower[i]);
  return clipToBounds(std::move(g), bounds);
}

UnitPoint UnitMap::unit(const Genome& g) const {
  UnitPoint u(g.size(), 0.0);
  for (std::size_t i = 0; i < g.size(); ++i) {
    const double span = bounds.upper[i] - bounds.lower[i];
    u[i] = span > 0.0 ? std::clamp((g[i] - bounds.lower[i]) / span, 0.0, 1.0) : 0.0;
  }
  return u;
}

std::vector<Genome> initialGenomes(const Bounds& bounds, const GaSettings& common) {
  const auto n = static_cast<std::size_t>(common.population);
  std::vector<Genome> genomes(n);
  for (std::size_t j = 0; j < n; ++j) {
    Rng rng = Rng::stream(common.seed, 0, j);
    genomes[j] =
        j < common.initial_genomes.size() ? common.initial_genomes[j] : randomGenome(bounds, rng);
  }
  return genomes;
}

unsigned pagmoSeed(std::uint64_t seed) {
  return static_cast<unsigned>(seed ^ (seed >> 32));
}

std::unique_ptr<PagmoStepper> startStepper(const PagmoStepperSettings& settings, const UnitMap& map,
                                           const std::vector<Genome>& genomes,
                                           const std::vector<ObjectiveVector>& fitness) {
  std::vector<UnitPoint> points;
  points.reserve(genomes.size());
  for (const Genome& g : genomes)
    points.push_back(map.unit(g));
  return makePagmoStepper(settings, points, fitness);
}

std::optional<SteppedGeneration> stepThroughBatch(PagmoStepper& stepper, const UnitMap& map,
                                                  const ObjectiveBatch& evaluate,
                                                  const std::stop_token& stop) {
  const std::vector<UnitPoint> asked = stepper.ask();
  SteppedGeneration out;
  out.candidates.reserve(asked.size());
  for (const auto& u : asked)
    out.candidates.push_back(map.genome(u));
  out.fitness = evaluate(out.candidates);
  if (stop.stop_requested())
    return std::nullopt;
  const std::function<ObjectiveVector(const UnitPoint&)> alone = [&](const UnitPoint& u) {
    return evaluate({map.genome(u)}).front();
  };
  stepper.tell(asked, out.fitness, alone);
  if (stop.stop_requested())
    return std::nullopt;  // a point evaluated alone may have been abandoned
  for (const auto& u : stepper.members())
    out.members.push_back(map.genome(u));
  out.member_fitness = stepper.memberFitness();
  return out;
}

std::vector<double> firstObjectives(const std::vector<ObjectiveVector>& objectives) {
  std::vector<double> out;
  out.reserve(objectives.size());
  for (const ObjectiveVector& f : objectives)
    out.push_back(f.front());
  return out;
}

}  // namespace rotorstudio::optim
