// NSGA-II (nsga2.hpp): the ZDT1 front reached within a fixed budget (Zitzler, Deb & Thiele 2000,
// "Comparison of multiobjective evolutionary algorithms: empirical results", Evol. Comput. 8(2):
// f1 = x1, g = 1 + 9 sum_{i>=2} x_i / (n - 1), f2 = g (1 - sqrt(f1 / g)), x in [0, 1]^n; the true
// front is g = 1, f2 = 1 - sqrt(f1), f1 in [0, 1]); every generation one batch of `population`
// candidates, none evaluated alone; bit-identical runs in order or shuffled over two threads;
// resume by replay; failures kept off the front; settings validation; the front helper.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <numeric>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "rotorstudio/optim/nsga2.hpp"
#include "rotorstudio/optim/pareto_front.hpp"
#include "support/optimizer_batches.hpp"

namespace {

using namespace rotorstudio::optim;
using namespace rotorstudio::test;

using MultiObjective = std::function<std::vector<double>(const Genome&)>;

constexpr std::size_t kZdtVariables = 10;

std::vector<double> zdt1(const Genome& x) {
  double sum = 0.0;
  for (std::size_t i = 1; i < x.size(); ++i)
    sum += x[i];
  const double g = 1.0 + 9.0 * sum / static_cast<double>(x.size() - 1);
  return {x[0], g * (1.0 - std::sqrt(x[0] / g))};
}

Bounds unitBox(std::size_t n) {
  return {Genome(n, 0.0), Genome(n, 1.0)};
}

GaSettings common(int population, int generations, std::uint64_t seed) {
  GaSettings s;
  s.population = population;
  s.generations = generations;
  s.seed = seed;
  return s;
}

ObjectiveBatchEvaluator inOrder(MultiObjective f) {
  return [f = std::move(f)](std::span<const Genome> d, std::span<std::vector<double>> out,
                            std::stop_token) {
    for (std::size_t i = 0; i < d.size(); ++i)
      out[i] = f(d[i]);
  };
}

// The batch split over two threads, the second walking its half backwards.
ObjectiveBatchEvaluator onTwoThreads(MultiObjective f) {
  return [f = std::move(f)](std::span<const Genome> d, std::span<std::vector<double>> out,
                            std::stop_token) {
    const std::size_t half = d.size() / 2;
    std::jthread first([&] {
      for (std::size_t i = 0; i < half; ++i)
        out[i] = f(d[i]);
    });
    std::jthread second([&] {
      for (std::size_t i = d.size(); i > half; --i)
        out[i - 1] = f(d[i - 1]);
    });
  };
}

// The distance from (f1, f2) to the curve f2 = 1 - sqrt(f1), f1 in [0, 1] (sampled at 20 001
// points: the sampling error is below 1e-4).
double distanceToZdt1Front(const std::vector<double>& f) {
  double best = std::numeric_limits<double>::infinity();
  constexpr int kSamples = 20000;
  for (int k = 0; k <= kSamples; ++k) {
    const double a = static_cast<double>(k) / kSamples;
    best = std::min(best, std::hypot(f[0] - a, f[1] - (1.0 - std::sqrt(a))));
  }
  return best;
}

std::vector<std::uint64_t> objectiveBits(const GenerationReport& r) {
  std::vector<std::uint64_t> out;
  for (const auto& f : r.objectives) {
    const auto b = bits(f);
    out.insert(out.end(), b.begin(), b.end());
  }
  return out;
}

void expectIdenticalFronts(const GaResult& a, const GaResult& b) {
  expectIdentical(a, b);
  ASSERT_EQ(a.history.size(), b.history.size());
  for (std::size_t g = 0; g < a.history.size(); ++g) {
    EXPECT_EQ(objectiveBits(a.history[g]), objectiveBits(b.history[g])) << "generation " << g;
    EXPECT_EQ(a.history[g].front, b.history[g].front) << "generation " << g;
  }
}

// ZDT1 with 10 variables, population 40, 250 generations (10 040 evaluations). The mean distance
// of the final front to the true front measured, seeds 1..10: 1.3e-4 to 1.7e-3 (seeds 1..3: 1.7e-3,
// 4.0e-4, 5.0e-4), and 1.2e-2 for seed 8, which ends with part of its front on a local one; after
// 150 generations seed 1 is still at 2.8e-2 (docs/optimizers.md). The limit, 5e-3, is three
// times the worst of seeds 1..3: a run that stops short of the front fails. The front spans f1
// from below 0.01 to above 0.95.
TEST(Nsga2, ReachesTheZdt1FrontWithinItsBudget) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const GaResult r =
        runNsga2(unitBox(kZdtVariables), common(40, 250, seed), {}, 2, inOrder(zdt1));
    ASSERT_EQ(r.status, GaStatus::Completed);
    const GenerationReport& last = r.history.back();
    ASSERT_GE(last.front.size(), 20u) << "seed " << seed;
    double sum = 0.0, low = 1.0, high = 0.0;
    for (const std::size_t i : last.front) {
      sum += distanceToZdt1Front(last.objectives[i]);
      low = std::min(low, last.objectives[i][0]);
      high = std::max(high, last.objectives[i][0]);
    }
    const double mean = sum / static_cast<double>(last.front.size());
    EXPECT_LT(mean, 5e-3) << "seed " << seed << ", a front of " << last.front.size();
    EXPECT_LT(low, 0.01) << "seed " << seed;
    EXPECT_GT(high, 0.95) << "seed " << seed;
  }
}

TEST(Nsga2, EvaluatesEachGenerationAsOneBatchOfThePopulation) {
  std::vector<std::size_t> batches;
  const auto inner = inOrder(zdt1);
  const ObjectiveBatchEvaluator counting =
      [&](std::span<const Genome> d, std::span<std::vector<double>> f, std::stop_token t) {
        batches.push_back(d.size());
        inner(d, f, t);
      };
  const GaResult r = runNsga2(unitBox(kZdtVariables), common(16, 6, 4), {}, 2, counting);
  EXPECT_EQ(batches, std::vector<std::size_t>(7, 16));  // generation 0, then 6 without alone
  EXPECT_EQ(r.evaluations, 7u * 16u);
  ASSERT_EQ(r.history.size(), 7u);
  for (const GenerationReport& g : r.history) {
    ASSERT_EQ(g.objectives.size(), 16u);
    for (std::size_t i = 0; i < g.objectives.size(); ++i)
      EXPECT_EQ(g.fitness[i], g.objectives[i][0]);
    EXPECT_EQ(g.front, nonDominatedFront(g.objectives));
    EXPECT_EQ(g.best_genome, g.population[g.front.front()]);
  }
}

TEST(Nsga2, IsBitIdenticalInOrderOrOnTwoThreadsAndDependsOnTheSeed) {
  const GaResult a = runNsga2(unitBox(kZdtVariables), common(24, 20, 7), {}, 2, inOrder(zdt1));
  const GaResult b = runNsga2(unitBox(kZdtVariables), common(24, 20, 7), {}, 2, onTwoThreads(zdt1));
  expectIdenticalFronts(a, b);
  const GaResult other = runNsga2(unitBox(kZdtVariables), common(24, 20, 8), {}, 2, inOrder(zdt1));
  EXPECT_NE(bits(a.population), bits(other.population));
}

// A run stopped after generation 4, then replayed with the stopped run's evaluations served from
// a cache, equals the uninterrupted run; the replay computes only what the first part did not.
TEST(Nsga2, ResumedByReplayEqualsTheUninterruptedRun) {
  const GaSettings settings = common(16, 12, 11);
  const GaResult whole = runNsga2(unitBox(kZdtVariables), settings, {}, 2, inOrder(zdt1));

  std::map<Genome, std::vector<double>> cache;
  const ObjectiveBatchEvaluator caching = [&](std::span<const Genome> d,
                                              std::span<std::vector<double>> f, std::stop_token) {
    for (std::size_t i = 0; i < d.size(); ++i)
      f[i] = cache.emplace(d[i], zdt1(d[i])).first->second;
  };
  std::stop_source stop;
  const GenerationObserver stopAfter4 = [&](const GenerationReport& g) {
    if (g.generation == 4)
      stop.request_stop();
  };
  const GaResult part =
      runNsga2(unitBox(kZdtVariables), settings, {}, 2, caching, stopAfter4, stop.get_token());
  EXPECT_EQ(part.status, GaStatus::Stopped);
  ASSERT_EQ(part.history.size(), 5u);

  std::size_t computed = 0;
  const ObjectiveBatchEvaluator replaying = [&](std::span<const Genome> d,
                                                std::span<std::vector<double>> f, std::stop_token) {
    for (std::size_t i = 0; i < d.size(); ++i) {
      auto found = cache.find(d[i]);
      if (found == cache.end()) {
        ++computed;
        found = cache.emplace(d[i], zdt1(d[i])).first;
      }
      f[i] = found->second;
    }
  };
  const GaResult resumed = runNsga2(unitBox(kZdtVariables), settings, {}, 2, replaying);
  expectIdenticalFronts(resumed, whole);
  EXPECT_GT(computed, 0u);
  EXPECT_LE(computed, 8u * 16u);  // generations 5..12 at most
}

// Candidates with x1 > 0.5 fail (NaN, or an entry left empty): none reaches the front or pagmo
// as NaN, the run completes and the failures are counted.
TEST(Nsga2, KeepsFailedCandidatesOffTheFront) {
  int failures = 0;
  const ObjectiveBatchEvaluator failing = [&](std::span<const Genome> d,
                                              std::span<std::vector<double>> f, std::stop_token) {
    for (std::size_t i = 0; i < d.size(); ++i) {
      if (d[i][0] > 0.5) {
        ++failures;
        if (i % 2 == 0)
          f[i] = {std::numeric_limits<double>::quiet_NaN(), 1.0};
        continue;  // odd: left empty
      }
      f[i] = zdt1(d[i]);
    }
  };
  const GaResult r = runNsga2(unitBox(kZdtVariables), common(16, 10, 5), {}, 2, failing);
  EXPECT_EQ(r.status, GaStatus::Completed);
  EXPECT_GT(failures, 0);
  int counted = 0;
  for (const GenerationReport& g : r.history) {
    counted += g.failed_candidates;
    ASSERT_FALSE(g.front.empty());
    for (const std::size_t i : g.front) {
      EXPECT_LE(g.population[i][0], 0.5);
      EXPECT_TRUE(std::isfinite(g.objectives[i][1]));
    }
    for (const auto& f : g.objectives) {
      EXPECT_FALSE(std::isnan(f[0]) || std::isnan(f[1]));
      EXPECT_EQ(std::isinf(f[0]), std::isinf(f[1]));
    }
  }
  EXPECT_EQ(counted, failures);
}

TEST(Nsga2, RefusesSettingsPagmoCannotRun) {
  const auto message = [](const GaSettings& s, const Nsga2Settings& n = {},
                          std::size_t objectives = 2) {
    try {
      runNsga2(unitBox(3), s, n, objectives, inOrder(zdt1));
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message(common(10, 2, 1)).find("population: must be a multiple of 4"),
            std::string::npos);
  EXPECT_NE(message(common(4, 2, 1)).find("population: must be at least 8"), std::string::npos);
  Nsga2Settings bad;
  bad.cr = 1.0;
  EXPECT_NE(message(common(8, 2, 1), bad).find("cr: must be in [0, 1)"), std::string::npos);
  bad = {};
  bad.eta_m = 0.5;
  EXPECT_NE(message(common(8, 2, 1), bad).find("eta_m"), std::string::npos);
  EXPECT_NE(message(common(8, 2, 1), {}, 1).find("objectives"), std::string::npos);
  EXPECT_EQ(message(common(8, 1, 1)), "accepted");
}

TEST(ParetoFront, KeepsTheDistinctFiniteNonDominatedPointsInOrder) {
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<std::vector<double>> points = {{2, 2}, {1, 3},     {3, 1},     {2, 3},
                                                   {1, 3}, {inf, inf}, {0.5, inf}, {3, 1}};
  EXPECT_EQ(nonDominatedFront(points), (std::vector<std::size_t>{1, 0, 2}));
  EXPECT_TRUE(dominates({1, 1}, {1, 2}));
  EXPECT_FALSE(dominates({1, 2}, {1, 2}));
  EXPECT_FALSE(dominates({0, 3}, {1, 2}));
  EXPECT_TRUE(nonDominatedFront({{inf, inf}}).empty());
}

}  // namespace
