#pragma once
// What the optimizer benchmarks share: the docs/validation.md item 19 test functions in 4 bounded
// variables (all optima f = 0) with their boxes, the median of a sample, and the seed loop that
// counts the evaluations to 1e-6.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <numbers>
#include <stop_token>
#include <vector>

#include "rotorstudio/optim/genetic_algorithm.hpp"

namespace rotorstudio::bench {

using optim::Genome;

struct TestFunction {
  double (*f)(const Genome&);
  double lower, upper;
};

inline double sphere(const Genome& x) {
  double f = 0.0;
  for (double v : x)
    f += v * v;
  return f;
}

inline double shiftedEllipsoid(const Genome& x) {
  constexpr double centre[4] = {1.0, -2.0, 0.5, 3.0};
  double f = 0.0;
  for (std::size_t i = 0; i < 4; ++i)
    f += static_cast<double>(i + 1) * std::pow(x[i] - centre[i], 2);
  return f;
}

inline double rosenbrock(const Genome& x) {
  double f = 0.0;
  for (std::size_t i = 0; i + 1 < 4; ++i)
    f += 100.0 * std::pow(x[i + 1] - x[i] * x[i], 2) + std::pow(1.0 - x[i], 2);
  return f;
}

inline double rastrigin(const Genome& x) {
  double f = 40.0;
  for (double v : x)
    f += v * v - 10.0 * std::cos(2.0 * std::numbers::pi * v);
  return f;
}

enum Function { kSphere, kEllipsoid, kRosenbrock, kRastrigin };
inline constexpr TestFunction kFunctions[] = {{sphere, -3.0, 7.0},
                                              {shiftedEllipsoid, -5.0, 5.0},
                                              {rosenbrock, -2.048, 2.048},
                                              {rastrigin, -5.12, 5.12}};

// The element at the middle of the sorted sample (the upper median for an even size).
inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

inline constexpr std::size_t kCap = 60'000;
inline constexpr double kTarget = 1e-6;
inline constexpr std::uint64_t kSeeds = 11;

// One optimizer run of a seed, stopped by the token once the best is below kTarget.
using SeedRun = std::function<optim::GaResult(std::uint64_t seed, const optim::BatchEvaluator&,
                                              const optim::GenerationObserver&, std::stop_token)>;

// Seeds 1..kSeeds of `run` on `fn`; counters: evaluations (median over the seeds of the
// evaluations to f < kTarget, kCap for a seed that does not get there), reached (seeds that got
// there), best (median best fitness at the end).
inline void countToOneMillionth(benchmark::State& state, const TestFunction& fn,
                                const SeedRun& run) {
  const auto evaluate = [&](std::span<const Genome> designs, std::span<double> fitness,
                            std::stop_token) {
    for (std::size_t i = 0; i < designs.size(); ++i)
      fitness[i] = fn.f(designs[i]);
  };
  std::vector<double> evaluations, best;
  double reached = 0.0;
  for (auto _ : state) {
    evaluations.clear();
    best.clear();
    reached = 0.0;
    for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
      std::stop_source stop;
      std::size_t needed = kCap;
      const auto observe = [&](const optim::GenerationReport& report) {
        if (report.best_fitness < kTarget && needed == kCap) {
          needed = report.evaluations;
          stop.request_stop();
        }
      };
      const optim::GaResult result = run(seed, evaluate, observe, stop.get_token());
      benchmark::DoNotOptimize(result.best_fitness);
      evaluations.push_back(static_cast<double>(needed));
      best.push_back(result.best_fitness);
      if (result.best_fitness < kTarget)
        reached += 1.0;
    }
  }
  state.counters["evaluations"] = median(evaluations);
  state.counters["reached"] = reached;
  state.counters["best"] = median(best);
}

}  // namespace rotorstudio::bench
