#include "optim/generation_steps.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace rotorstudio::optim {

namespace {
constexpr double kInfinity = std::numeric_limits<double>::infinity();
}  // namespace

GenerationReport summarizeGeneration(int generation, std::vector<Genome> population,
                                     std::vector<double> fitness) {
  GenerationReport report;
  report.generation = generation;
  report.best_fitness = kInfinity;
  report.worst_fitness = -kInfinity;
  double sum = 0.0;
  int finite = 0;
  std::size_t best = 0;
  for (std::size_t i = 0; i < fitness.size(); ++i) {
    const double f = fitness[i];
    if (f < report.best_fitness) {
      report.best_fitness = f;
      best = i;
    }
    if (isFeasibleFitness(f)) {
      sum += f;
      ++finite;
      report.worst_fitness = std::max(report.worst_fitness, f);
    } else if (f > 0.0) {
      ++report.failed;
    }
  }
  report.mean_fitness = finite > 0 ? sum / finite : kInfinity;
  if (finite == 0)
    report.worst_fitness = kInfinity;
  report.best_genome = population[best];
  report.population = std::move(population);
  report.fitness = std::move(fitness);
  return report;
}

int countFailures(const std::vector<double>& fitness) {
  return static_cast<int>(
      std::count_if(fitness.begin(), fitness.end(), [](double f) { return f == kInfinity; }));
}

std::vector<double> evaluateCounted(const BatchEvaluator& evaluate,
                                    const std::vector<Genome>& designs, std::stop_token stop,
                                    std::size_t& evaluations) {
  std::vector<double> fitness(designs.size(), std::numeric_limits<double>::quiet_NaN());
  if (!designs.empty())
    evaluate(designs, fitness, stop);
  for (double& f : fitness)
    f = fitnessOrInfinity(f);
  if (!stop.stop_requested())
    evaluations += designs.size();
  return fitness;
}

void recordGeneration(GaResult& result, GenerationReport report, int failed_candidates,
                      const GenerationObserver& observe) {
  report.failed_candidates = failed_candidates;
  report.evaluations = result.evaluations;
  const bool improved = report.best_fitness < result.best_fitness;
  if (improved || result.best_genome.empty()) {
    result.best_fitness = report.best_fitness;
    result.best_genome = report.best_genome;
  }
  report.generations_without_improvement =
      (improved || result.history.empty())
          ? 0
          : result.history.back().generations_without_improvement + 1;
  result.population = report.population;
  result.fitness = report.fitness;
  result.history.push_back(std::move(report));
  if (observe)
    observe(result.history.back());
}

}  // namespace rotorstudio::optim
