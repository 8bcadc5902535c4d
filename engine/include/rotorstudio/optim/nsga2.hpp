#pragma once
// NSGA-II, the elitist non-dominated sorting genetic algorithm of Deb, Pratap, Agarwal & Meyarivan
// (2002, IEEE Trans. Evol. Comput. 6(2)), as pagmo2's pagmo::nsga2 runs it, over a box of real
// variables with two or more objectives, all minimised, on the pagmo optimizers' interface
// (pagmo_optimizers.hpp): one batch call per generation, a GenerationReport per generation and a
// GaResult at the end.
//
// Generation 0 is `population` genomes: `initial_genomes` first, then genomes uniform within the
// bounds from Rng::stream(seed, 0, j), evaluated in one batch. Each later generation is one
// NSGA-II generation over the unit box mapped linearly onto the bounds: `population` offspring
// (binary tournaments on rank and crowding distance, simulated binary crossover, polynomial
// mutation), evaluated as one batch (dry run, then the generation with the batch's fitness
// served back: pagmo_generation.hpp), and the best `population` of parents and offspring by
// rank, then crowding distance, kept.
//
// Failures: a candidate that fails (+infinity, NaN, or an objective vector of the wrong length)
// is +infinity on every objective, which pagmo sees as the largest finite double: dominated by
// every finite vector (pagmo_stepper.hpp). It is never on the front.
// Reports: `objectives` holds every member's objective vector and `front` the non-dominated
// members (pareto_front.hpp); the single-objective fields are those of the first objective:
// fitness[i] = objectives[i][0], mean and worst over the population, best_fitness and best_genome
// the front's member with the lowest first objective (the population's first member if the front
// is empty). generations_without_improvement counts generations since that best last strictly
// decreased (information only: a run ends after `generations`, or Stopped as for the GA).
//
// Determinism and resume: as for the pagmo optimizers, a run depends only on the bounds, the
// settings and the objective values, never on the evaluation order or the threads; a run is
// continued by replay (the same settings with every stored evaluation served from a cache).
#include <cstddef>
#include <functional>
#include <span>
#include <stop_token>
#include <vector>

#include "rotorstudio/optim/genetic_algorithm.hpp"
#include "rotorstudio/optim/pagmo_optimizers.hpp"

namespace rotorstudio::optim {

// Fills objectives[i] (a vector of the run's objective count) for designs[i]; may return early
// once the token is requested (an entry left empty is a failure).
using ObjectiveBatchEvaluator =
    std::function<void(std::span<const Genome> designs, std::span<std::vector<double>> objectives,
                       std::stop_token stop)>;

// One NSGA-II run with `objectives` objectives (2 or more). Validates the bounds, the settings
// (validatePagmoSettings with OptimizerKind::Nsga2; stall_generations must be 0) and the
// initial genomes: std::invalid_argument ("optimizer settings: FIELD: PROBLEM (got VALUE)").
GaResult runNsga2(const Bounds& bounds, const GaSettings& common, const Nsga2Settings& settings,
                  std::size_t objectives, const ObjectiveBatchEvaluator& evaluate,
                  const GenerationObserver& observe = {}, std::stop_token stop = {});

}  // namespace rotorstudio::optim
