#pragma once
// What the pagmo optimizers share (pagmo_optimizers.hpp, nsga2.hpp): the map between the bounds
// and the unit box pagmo searches, generation 0, and one pagmo generation through one batch of
// evaluations: the generation dry-run on a copy of the algorithm's state to learn the points it
// asks for, those evaluated as one batch, then the generation run on the real state with the
// batch's fitness served back (pagmo_stepper.hpp).
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <stop_token>
#include <vector>

#include "pagmo_stepper.hpp"
#include "rotorstudio/optim/genetic_algorithm.hpp"

namespace rotorstudio::optim {

// The linear map between the unit box and the bounds.
struct UnitMap {
  const Bounds& bounds;

  // The genome of a unit point (clipped to the bounds).
  Genome genome(const UnitPoint& u) const;
  // The unit point of a genome (clamped to [0, 1]; a fixed variable at 0).
  UnitPoint unit(const Genome& g) const;
};

// Generation 0 of a pagmo optimizer: `common.population` genomes, common.initial_genomes first,
// then genomes uniform within the bounds from Rng::stream(seed, 0, j), as the GA draws them.
std::vector<Genome> initialGenomes(const Bounds& bounds, const GaSettings& common);

// The seed of the pagmo algorithm's generator for a run of seed `seed`.
unsigned pagmoSeed(std::uint64_t seed);

// The first objective of each vector (a single-objective run's fitness; a pareto run's figure
// for the single-objective columns).
std::vector<double> firstObjectives(const std::vector<ObjectiveVector>& objectives);

// The fitness vectors of a batch of genomes, one per genome, in order.
using ObjectiveBatch = std::function<std::vector<ObjectiveVector>(const std::vector<Genome>&)>;

// A new stepper whose population is `genomes` with their `fitness`, already evaluated.
std::unique_ptr<PagmoStepper> startStepper(const PagmoStepperSettings& settings, const UnitMap& map,
                                           const std::vector<Genome>& genomes,
                                           const std::vector<ObjectiveVector>& fitness);

// One pagmo generation: its candidates (as genomes) with their fitness, and the population after.
struct SteppedGeneration {
  std::vector<Genome> candidates;
  std::vector<ObjectiveVector> fitness;
  std::vector<Genome> members;
  std::vector<ObjectiveVector> member_fitness;
};

// One generation of `stepper`: the points its dry run asks for evaluated by one call of
// `evaluate`, then the real generation with their fitness served back; a point the real run asks
// for that the dry run did not is evaluated alone (one call of `evaluate` each). Nullopt when a
// stop was requested after the batch or after a point evaluated alone (the stepper must then not
// be used again: the generation is abandoned with the run).
std::optional<SteppedGeneration> stepThroughBatch(PagmoStepper& stepper, const UnitMap& map,
                                                  const ObjectiveBatch& evaluate,
                                                  const std::stop_token& stop);

}  // namespace rotorstudio::optim
