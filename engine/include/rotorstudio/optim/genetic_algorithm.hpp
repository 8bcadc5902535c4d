#pragma once
// The hybrid real-coded genetic algorithm of Murugan & Ganguli (section 4; docs/model.md section
// 9), minimising a fitness (lower is better) over a box of real variables.
//
// Generation 0 is `population` genomes uniform within the bounds. Each later generation g:
//   - the `elitism` fittest individuals of generation g - 1 are copied unchanged (with their
//     fitness, not re-evaluated) to the front of generation g;
//   - the remaining population - elitism places are filled pair by pair: pair k draws two
//     distinct parents by tournament, and every enabled operator makes offspring from the same
//     two parents (averaging crossover: 2, heuristic crossover: 2, heuristic mutation: one mutant
//     of each parent, 2); the two fittest offspring of the pair (ties in operator order) take
//     the pair's two places (the last pair takes one when the count is odd). Parents never
//     compete with their offspring: the paper's "offspring ... replace the parents"; elitism
//     is what keeps the best.
// Every draw comes from Rng::stream(seed, g, j): j the individual in generation 0, j the pair
// afterwards, and nothing else consumes random numbers, so a run depends only on the bounds, the
// settings and the fitness values, never on the order or the threads in which the caller
// evaluates a batch.
//
// Fitness goes through one batch call a generation (the initial population, then all offspring
// of all pairs), which the caller may evaluate in parallel. A failed evaluation is +infinity;
// NaN, or an entry the call leaves unwritten, is taken as +infinity. A batch is never split.
//
// Termination: after `generations` generations (Completed); when the best fitness so far has not
// strictly decreased for `stall_generations` generations (Stalled; 0 disables); or when the stop
// token is requested (Stopped). The token is checked before each batch and after it, and is
// handed to the batch call so the caller can abandon evaluations; a batch during which a stop
// was requested is discarded whole, so the result is always the last complete generation. A
// stop during generation 0 leaves an empty population and history and an empty best genome.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <span>
#include <stop_token>
#include <vector>

#include "rotorstudio/optim/genetic_operators.hpp"

namespace rotorstudio::optim {

struct GaOperators {
  bool averaging_crossover = true;
  bool heuristic_crossover = true;
  bool heuristic_mutation = true;
};

struct GaSettings {
  int population = 20;
  int generations = 30;         // generations after the initial population
  double crossover_rate = 0.5;  // c of the heuristic crossover
  double mutation_rate = 0.2;   // m of the heuristic mutation
  GaOperators operators;
  int tournament_size = 2;
  int elitism = 1;            // fittest individuals copied to the next generation
  int stall_generations = 0;  // 0: no stall termination
  std::uint64_t seed = 0;
  // Individuals placed first in the initial population (a known design, such as a study's
  // baseline); the others are random as without them. Each must lie inside the bounds, and
  // there must be fewer than `population` (GeneticAlgorithm's constructor checks both). With
  // elitism, the best of a run is then never worse than the best of them. Not part of a study
  // file: the study runner sets it.
  std::vector<Genome> initial_genomes;

  // Throws std::invalid_argument ("GA settings: FIELD: PROBLEM (got VALUE)") unless
  // population >= 2, generations >= 0, both rates finite and positive, at least one operator,
  // 1 <= tournament_size <= population (draws are with replacement), 0 <= elitism <=
  // population - 1, stall_generations >= 0, fewer initial_genomes than population.
  void validate() const;
  // Offspring made by one pair: 2 per enabled operator.
  int offspringPerPair() const;
  // Pairs per generation: ceil((population - elitism) / 2).
  int pairsPerGeneration() const;
};

// One generation, as the observer sees it and the history keeps it.
struct GenerationReport {
  int generation = 0;  // 0: the initial population
  double best_fitness = 0.0;
  // Over the feasible fitness values (isFeasibleFitness; +infinity if there is none).
  double mean_fitness = 0.0;
  double worst_fitness = 0.0;  // the largest feasible value (+infinity if there is none)
  int failed = 0;              // individuals with infinite fitness
  // Candidates evaluated for this generation (the initial population, or all the offspring)
  // with infinite fitness: failures that selection then drops are counted here, not in `failed`.
  int failed_candidates = 0;
  Genome best_genome;
  std::size_t evaluations = 0;  // designs sent to the batch call so far, this generation included
  int generations_without_improvement = 0;  // the stall counter after this generation
  std::vector<Genome> population;           // the generation itself, elites first
  std::vector<double> fitness;              // NaN already replaced by +infinity
  // A multi-objective run's (nsga2.hpp; empty otherwise): each member's objective vector
  // (+infinity on every objective for a failure), of which `fitness` holds the first objective,
  // and the indices of the members on the non-dominated front (pareto_front.hpp).
  std::vector<std::vector<double>> objectives;
  std::vector<std::size_t> front;
};

enum class GaStatus { Completed, Stalled, Stopped };
const char* toString(GaStatus status);

struct GaResult {
  GaStatus status = GaStatus::Completed;
  std::vector<Genome> population;  // the last complete generation
  std::vector<double> fitness;
  Genome best_genome;  // the fittest individual ever seen (first found on a tie)
  double best_fitness = std::numeric_limits<double>::infinity();
  std::vector<GenerationReport> history;  // one report per complete generation
  std::size_t evaluations = 0;            // designs sent in complete batches
};

// Fills fitness[i] for designs[i]; may return early once the token is requested.
using BatchEvaluator = std::function<void(std::span<const Genome> designs,
                                          std::span<double> fitness, std::stop_token stop)>;
using GenerationObserver = std::function<void(const GenerationReport& report)>;

class GeneticAlgorithm {
 public:
  // Validates bounds and settings (std::invalid_argument).
  GeneticAlgorithm(Bounds bounds, GaSettings settings);

  GaResult run(const BatchEvaluator& evaluate, const GenerationObserver& observe = {},
               std::stop_token stop = {}) const;
  // Continues a run of the same bounds and settings from the last generation of `previous`
  // (e.g. rebuilt from a study database); the result is bit-identical to the uninterrupted run,
  // and its history and evaluation count include the previous ones. A `previous` without history
  // starts from scratch. Throws std::invalid_argument if its population does not fit the settings
  // and bounds.
  GaResult resume(const GaResult& previous, const BatchEvaluator& evaluate,
                  const GenerationObserver& observe = {}, std::stop_token stop = {}) const;

  const Bounds& bounds() const { return bounds_; }
  const GaSettings& settings() const { return settings_; }

 private:
  Bounds bounds_;
  GaSettings settings_;
};

}  // namespace rotorstudio::optim
