#pragma once
// What every optimizer does alike in a generation (the paper's GA and the pagmo2 optimizers):
// evaluating a batch and summarizing the generation (genetic_algorithm.hpp's GenerationReport).
#include <cstddef>
#include <stop_token>
#include <vector>

#include "rotorstudio/optim/genetic_algorithm.hpp"

namespace rotorstudio::optim {

// A generation's report with generation, best (the population's fittest, the first on a tie),
// mean and worst (over the feasible values, isFeasibleFitness; +infinity when there is none),
// failed (entries at
// +infinity), best_genome, population and fitness (moved in; NaN must already be replaced by
// +infinity). The other fields are left at their defaults for the caller.
GenerationReport summarizeGeneration(int generation, std::vector<Genome> population,
                                     std::vector<double> fitness);

// How many entries of a batch's fitness are +infinity (failed evaluations).
int countFailures(const std::vector<double>& fitness);

// Ends an optimizer's generation: `report` gets the failures, the run's evaluation count and its
// stall count (0 when its best improves on the run's, else the last report's plus one); its best
// becomes the run's when it is better (or the run has none); it becomes the run's population and
// fitness, is appended to the history and is then observed.
void recordGeneration(GaResult& result, GenerationReport report, int failed_candidates,
                      const GenerationObserver& observe);

// The fitness of every design through `evaluate` (NaN and unwritten entries as +infinity); adds
// the batch's size to `evaluations` unless a stop was requested meanwhile. An empty batch is not
// sent.
std::vector<double> evaluateCounted(const BatchEvaluator& evaluate,
                                    const std::vector<Genome>& designs, std::stop_token stop,
                                    std::size_t& evaluations);

}  // namespace rotorstudio::optim
