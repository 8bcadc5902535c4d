// The pagmo optimizers (pagmo_optimizers.hpp) beside the paper's GA (bench_ga.cpp).
// BM_OptimizerToOneMillionth: evaluations to bring the best fitness below 1e-6 on the
// docs/validation.md item 19 functions, population 20, seeds 1..11, cap 60000 evaluations; counters
// as bench_ga's (evaluations: median to 1e-6, the cap for a seed that does not get there; reached:
// seeds of 11; best: median best at the end).
// BM_CaseTwo: the paper's case II (min-max, linear inflow, unsteady aerodynamics) at the paper's
// budget of 1820 evaluations on 2 threads, one optimizer and one seed per benchmark (minutes
// each: select with --benchmark_filter); counters: J (the best min-max objective), evaluations
// to J <= 0.7786 (within 0.5 % of the best known 0.7747; 0 when not reached), computed
// evaluations. Results go to docs/optimizers.md.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <stop_token>
#include <vector>

#include "rotorstudio/optim/pagmo_optimizers.hpp"
#include "rotorstudio/resources.hpp"
#include "rotorstudio/study/study_file.hpp"
#include "rotorstudio/study/study_runner.hpp"
#include "support/test_functions.hpp"

namespace {

namespace optim = rotorstudio::optim;
namespace study = rotorstudio::study;
using namespace rotorstudio::bench;

constexpr double kCaseTwoTarget = 0.7786;

void BM_OptimizerToOneMillionth(benchmark::State& state) {
  const TestFunction& fn = kFunctions[state.range(0)];
  const auto kind = static_cast<optim::OptimizerKind>(state.range(1));
  const optim::Bounds bounds{Genome(4, fn.lower), Genome(4, fn.upper)};
  countToOneMillionth(state, fn,
                      [&](std::uint64_t seed, const optim::BatchEvaluator& evaluate,
                          const optim::GenerationObserver& observe, std::stop_token stop) {
                        optim::GaSettings s;
                        s.seed = seed;
                        s.generations =
                            static_cast<int>(kCap / static_cast<std::size_t>(s.population)) - 1;
                        return optim::runPagmoOptimizer(kind, bounds, s, optim::PagmoSettings{},
                                                        evaluate, observe, std::move(stop));
                      });
}
BENCHMARK(BM_OptimizerToOneMillionth)
    ->ArgNames({"function", "optimizer"})
    ->ArgsProduct({{kSphere, kEllipsoid, kRosenbrock, kRastrigin},
                   {static_cast<int>(optim::OptimizerKind::Cmaes),
                    static_cast<int>(optim::OptimizerKind::De)}})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

void BM_CaseTwo(benchmark::State& state) {
  study::StudySpec s = study::presetStudy(2, rotorstudio::resources::find);
  study::switchOptimizer(s, static_cast<optim::OptimizerKind>(state.range(0)));  // 1820
  s.ga.seed = static_cast<std::uint64_t>(state.range(1));
  s.threads = 2;
  double best = 0.0, to_target = 0.0, computed = 0.0;
  for (auto _ : state) {
    study::StudyRunner runner(s);
    to_target = 0.0;
    const study::StudyResult r = runner.run([&](const study::StudyProgress& p) {
      if (to_target == 0.0 && p.best_objective <= kCaseTwoTarget)
        to_target = static_cast<double>(p.evaluations);
    });
    best = r.best_objective;
    computed = static_cast<double>(r.computed);
  }
  state.counters["J"] = best;
  state.counters["evaluations_to_target"] = to_target;
  state.counters["computed"] = computed;
}
BENCHMARK(BM_CaseTwo)
    ->ArgNames({"optimizer", "seed"})
    ->ArgsProduct({{0, 1, 2}, {1, 2, 3, 4, 5}})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

}  // namespace
