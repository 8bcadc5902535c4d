#include "rotorstudio/optim/genetic_algorithm.hpp"

#include "optim/generation_steps.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>

namespace rotorstudio::optim {

namespace {
constexpr double kInfinity = std::numeric_limits<double>::infinity();

[[noreturn]] void badSetting(const char* field, const std::string& problem,
                             const std::string& value) {
  throw std::invalid_argument(std::string("GA settings: ") + field + ": " + problem + " (got " +
                              value + ")");
}

void requireAtLeast(const char* field, int value, int minimum) {
  if (value < minimum)
    badSetting(field, "must be at least " + std::to_string(minimum), std::to_string(value));
}

void requirePositiveRate(const char* field, double value) {
  if (!std::isfinite(value) || !(value > 0.0))
    badSetting(field, "must be finite and positive", std::to_string(value));
}

std::size_t toIndex(int n) {
  return static_cast<std::size_t>(n);
}

// Indices of `fitness` from fittest to least fit; equal values keep their order.
std::vector<std::size_t> ranking(std::span<const double> fitness) {
  std::vector<std::size_t> order(fitness.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return fitterThan(fitness[a], fitness[b]);
  });
  return order;
}

}  // namespace

void GaSettings::validate() const {
  requireAtLeast("population", population, 2);
  requireAtLeast("generations", generations, 0);
  requirePositiveRate("crossover_rate", crossover_rate);
  requirePositiveRate("mutation_rate", mutation_rate);
  if (!operators.averaging_crossover && !operators.heuristic_crossover &&
      !operators.heuristic_mutation) {
    badSetting("operators", "at least one operator must be enabled", "none");
  }
  requireAtLeast("tournament_size", tournament_size, 1);
  if (tournament_size > population) {
    badSetting("tournament_size", "must not exceed the population of " + std::to_string(population),
               std::to_string(tournament_size));
  }
  requireAtLeast("elitism", elitism, 0);
  if (elitism >= population) {
    badSetting("elitism", "must be below the population of " + std::to_string(population),
               std::to_string(elitism));
  }
  requireAtLeast("stall_generations", stall_generations, 0);
  if (initial_genomes.size() >= static_cast<std::size_t>(population)) {
    badSetting("initial_genomes",
               "must be fewer than the population of " + std::to_string(population),
               std::to_string(initial_genomes.size()));
  }
}

int GaSettings::offspringPerPair() const {
  return 2 * (static_cast<int>(operators.averaging_crossover) +
              static_cast<int>(operators.heuristic_crossover) +
              static_cast<int>(operators.heuristic_mutation));
}

int GaSettings::pairsPerGeneration() const {
  return (population - elitism + 1) / 2;
}

const char* toString(GaStatus status) {
  switch (status) {
    case GaStatus::Completed:
      return "completed";
    case GaStatus::Stalled:
      return "stalled";
    case GaStatus::Stopped:
      return "stopped";
  }
  return "unknown";
}

GeneticAlgorithm::GeneticAlgorithm(Bounds bounds, GaSettings settings)
    : bounds_(std::move(bounds)), settings_(std::move(settings)) {
  bounds_.validate();
  settings_.validate();
  for (const Genome& g : settings_.initial_genomes) {
    if (!bounds_.contains(g))
      throw std::invalid_argument("GA settings: initial_genomes: a genome outside the bounds");
  }
}

GaResult GeneticAlgorithm::run(const BatchEvaluator& evaluate, const GenerationObserver& observe,
                               std::stop_token stop) const {
  return resume(GaResult{}, evaluate, observe, std::move(stop));
}

namespace {
// The state of one run between generations, and the steps that change it.
class Run {
 public:
  Run(const Bounds& bounds, const GaSettings& settings, const BatchEvaluator& evaluate,
      const GenerationObserver& observe, std::stop_token stop)
      : bounds_(bounds),
        settings_(settings),
        evaluate_(evaluate),
        observe_(observe),
        stop_(std::move(stop)) {
    result_.best_fitness = kInfinity;
  }

  void restore(const GaResult& previous) {
    const auto n = toIndex(settings_.population);
    bool fits = previous.population.size() == n && previous.fitness.size() == n &&
                previous.best_genome.size() == bounds_.size();
    for (const auto& x : previous.population)
      fits = fits && x.size() == bounds_.size();
    if (!fits) {
      throw std::invalid_argument(
          "GeneticAlgorithm::resume: the previous population does not match the settings and "
          "bounds");
    }
    result_ = previous;
  }

  GaResult finish(GaStatus status) {
    result_.status = status;
    return std::move(result_);
  }

  // Generation 0; false if a stop was requested.
  bool initialize() {
    if (stop_.stop_requested())
      return false;
    std::vector<Genome> population(toIndex(settings_.population));
    const std::vector<Genome>& given = settings_.initial_genomes;
    for (std::size_t j = 0; j < population.size(); ++j) {
      Rng rng = Rng::stream(settings_.seed, 0, j);
      population[j] = j < given.size() ? given[j] : randomGenome(bounds_, rng);
    }
    auto fitness = evaluateBatch(population);
    if (stop_.stop_requested())
      return false;
    const int failed = countFailures(fitness);
    record(0, std::move(population), std::move(fitness), failed);
    return true;
  }

  // Generation `last + 1`; false if a stop was requested.
  bool advance() {
    const GenerationReport& last = result_.history.back();
    const int generation = last.generation + 1;
    const auto per_pair = toIndex(settings_.offspringPerPair());
    const auto pairs = toIndex(settings_.pairsPerGeneration());
    std::vector<Genome> offspring;
    offspring.reserve(pairs * per_pair);
    for (std::size_t k = 0; k < pairs; ++k)
      breed(last, generation, k, offspring);
    const auto offspring_fitness = evaluateBatch(offspring);
    if (stop_.stop_requested())
      return false;

    std::vector<Genome> population;
    std::vector<double> fitness;
    const auto n = toIndex(settings_.population);
    population.reserve(n);
    fitness.reserve(n);
    const auto elites = ranking(last.fitness);
    for (std::size_t e = 0; e < toIndex(settings_.elitism); ++e) {
      population.push_back(last.population[elites[e]]);
      fitness.push_back(last.fitness[elites[e]]);
    }
    for (std::size_t k = 0; k < pairs; ++k) {
      const std::span<const double> family(offspring_fitness.data() + k * per_pair, per_pair);
      const auto order = ranking(family);
      for (std::size_t r = 0; r < 2 && population.size() < n; ++r) {
        population.push_back(std::move(offspring[k * per_pair + order[r]]));
        fitness.push_back(family[order[r]]);
      }
    }
    record(generation, std::move(population), std::move(fitness), countFailures(offspring_fitness));
    return true;
  }

  bool finished(GaStatus& status) const {
    const GenerationReport& last = result_.history.back();
    if (last.generation >= settings_.generations) {
      status = GaStatus::Completed;
      return true;
    }
    if (settings_.stall_generations > 0 &&
        last.generations_without_improvement >= settings_.stall_generations) {
      status = GaStatus::Stalled;
      return true;
    }
    if (stop_.stop_requested()) {
      status = GaStatus::Stopped;
      return true;
    }
    return false;
  }

  bool empty() const { return result_.history.empty(); }

 private:
  // The offspring of pair k of `generation`, bred from the previous generation `last`.
  void breed(const GenerationReport& last, int generation, std::size_t k,
             std::vector<Genome>& offspring) const {
    Rng rng = Rng::stream(settings_.seed, static_cast<std::uint64_t>(generation), k);
    const auto size = toIndex(settings_.tournament_size);
    const std::size_t first = tournamentSelect(last.fitness, size, rng);
    const std::size_t second = tournamentSelect(last.fitness, size, rng, first);
    const Genome& x = last.population[first];
    const Genome& y = last.population[second];
    if (settings_.operators.averaging_crossover) {
      for (auto& child : averagingCrossover(x, y, bounds_, rng))
        offspring.push_back(std::move(child));
    }
    if (settings_.operators.heuristic_crossover) {
      for (auto& child : heuristicCrossover(x, y, bounds_, settings_.crossover_rate, rng))
        offspring.push_back(std::move(child));
    }
    if (settings_.operators.heuristic_mutation) {
      offspring.push_back(heuristicMutation(x, bounds_, settings_.mutation_rate, rng));
      offspring.push_back(heuristicMutation(y, bounds_, settings_.mutation_rate, rng));
    }
  }

  std::vector<double> evaluateBatch(const std::vector<Genome>& designs) {
    return evaluateCounted(evaluate_, designs, stop_, result_.evaluations);
  }

  void record(int generation, std::vector<Genome> population, std::vector<double> fitness,
              int failed_candidates) {
    recordGeneration(result_,
                     summarizeGeneration(generation, std::move(population), std::move(fitness)),
                     failed_candidates, observe_);
  }

  const Bounds& bounds_;
  const GaSettings& settings_;
  const BatchEvaluator& evaluate_;
  const GenerationObserver& observe_;
  std::stop_token stop_;
  GaResult result_;
};
}  // namespace

GaResult GeneticAlgorithm::resume(const GaResult& previous, const BatchEvaluator& evaluate,
                                  const GenerationObserver& observe, std::stop_token stop) const {
  Run run(bounds_, settings_, evaluate, observe, std::move(stop));
  if (!previous.history.empty())
    run.restore(previous);
  if (run.empty() && !run.initialize())
    return run.finish(GaStatus::Stopped);
  GaStatus status = GaStatus::Completed;
  while (!run.finished(status)) {
    if (!run.advance())
      return run.finish(GaStatus::Stopped);
  }
  return run.finish(status);
}

}  // namespace rotorstudio::optim
