// Evaluations the hybrid real-coded GA (genetic_algorithm.hpp) needs to bring the best fitness
// within 1e-6 of the optimum (all four optima are f = 0) of the docs/validation.md item 19
// functions in 4 bounded variables, for a few settings. Each benchmark runs seeds 1..11 with a cap
// of 60000 evaluations; counters:
//   evaluations  median over the seeds of the evaluations to f < 1e-6 (the cap for a seed that
//                does not get there, so a median equal to the cap means most did not);
//   reached      seeds (of 11) that got below 1e-6 within the cap;
//   best         median of the best fitness at the end (at 1e-6 for those that reached it).
// BM_GaPaperBudget: the best fitness (median and worst over the seeds) after the paper's budget,
// the default settings (population 20, 30 generations: 1820 evaluations).
// The figures are deterministic (fixed seeds); the time is the cost of the GA itself with a
// trivial fitness. Results go to docs/genetic_algorithm.md.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <stop_token>
#include <vector>

#include "rotorstudio/optim/genetic_algorithm.hpp"
#include "support/test_functions.hpp"

namespace {

namespace optim = rotorstudio::optim;
using optim::Genome;
using namespace rotorstudio::bench;

enum Operators { kAll, kCrossoverOnly, kNoHeuristicCrossover };

optim::GaSettings settings(int population, Operators operators, std::uint64_t seed) {
  optim::GaSettings s;
  s.population = population;
  s.seed = seed;
  if (operators == kCrossoverOnly)
    s.operators.heuristic_mutation = false;
  if (operators == kNoHeuristicCrossover)
    s.operators.heuristic_crossover = false;
  const auto per_generation =
      static_cast<std::size_t>(s.pairsPerGeneration() * s.offspringPerPair());
  s.generations = static_cast<int>((kCap - static_cast<std::size_t>(population)) / per_generation);
  return s;
}

void BM_GaToOneMillionth(benchmark::State& state) {
  const TestFunction& fn = kFunctions[state.range(0)];
  const int population = static_cast<int>(state.range(1));
  const auto operators = static_cast<Operators>(state.range(2));
  const optim::Bounds bounds{Genome(4, fn.lower), Genome(4, fn.upper)};
  countToOneMillionth(state, fn,
                      [&](std::uint64_t seed, const optim::BatchEvaluator& evaluate,
                          const optim::GenerationObserver& observe, std::stop_token stop) {
                        const optim::GeneticAlgorithm ga(bounds,
                                                         settings(population, operators, seed));
                        return ga.run(evaluate, observe, std::move(stop));
                      });
}

void BM_GaPaperBudget(benchmark::State& state) {
  const TestFunction& fn = kFunctions[state.range(0)];
  const optim::Bounds bounds{Genome(4, fn.lower), Genome(4, fn.upper)};
  const auto evaluate = [&](std::span<const Genome> designs, std::span<double> fitness,
                            std::stop_token) {
    for (std::size_t i = 0; i < designs.size(); ++i)
      fitness[i] = fn.f(designs[i]);
  };
  std::vector<double> best;
  std::size_t evaluations = 0;
  for (auto _ : state) {
    best.clear();
    for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
      optim::GaSettings s;
      s.seed = seed;
      const optim::GaResult result = optim::GeneticAlgorithm(bounds, s).run(evaluate);
      best.push_back(result.best_fitness);
      evaluations = result.evaluations;
    }
  }
  state.counters["evaluations"] = static_cast<double>(evaluations);
  state.counters["best"] = median(best);
  state.counters["worst_best"] = *std::max_element(best.begin(), best.end());
}
BENCHMARK(BM_GaPaperBudget)
    ->ArgName("function")
    ->DenseRange(kSphere, kRastrigin)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

void arguments(benchmark::internal::Benchmark* b) {
  b->ArgNames({"function", "population", "operators"});
  for (int f : {kSphere, kEllipsoid, kRosenbrock, kRastrigin}) {
    b->Args({f, 20, kAll});
    b->Args({f, 40, kAll});
    b->Args({f, 20, kCrossoverOnly});
    b->Args({f, 20, kNoHeuristicCrossover});
  }
}
BENCHMARK(BM_GaToOneMillionth)->Apply(arguments)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace
