// The hybrid real-coded GA (genetic_algorithm.hpp). docs/validation.md item 19: sphere, shifted
// ellipsoid, Rosenbrock and Rastrigin in 4 bounded variables, fixed seeds, the paper's settings
// (population 20, c = 0.5, m = 0.2, tournament 2, elitism 1); the thresholds are what the
// algorithm reaches for these seeds (docs/genetic_algorithm.md), evaluation counts are in
// bench/bench_ga.cpp. Item 20: bit-identical runs whether a batch is evaluated in order or
// shuffled over two threads; another seed gives another run. Also: the generation and evaluation
// bookkeeping, elitism, stall termination, stop through the token (before a run, inside a batch,
// from another thread), resume, settings validation, infinite and NaN fitness.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "rotorstudio/optim/genetic_algorithm.hpp"
#include "support/optimizer_batches.hpp"

namespace {

using namespace rotorstudio::optim;
using namespace rotorstudio::test;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const Genome kEllipsoidCentre = {1.0, -2.0, 0.5, 3.0};
double shiftedEllipsoid(const Genome& x) {
  double f = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double d = x[i] - kEllipsoidCentre[i];
    f += static_cast<double>(i + 1) * d * d;
  }
  return f;
}

double rosenbrock(const Genome& x) {
  double f = 0.0;
  for (std::size_t i = 0; i + 1 < x.size(); ++i) {
    const double a = x[i + 1] - x[i] * x[i];
    const double b = 1.0 - x[i];
    f += 100.0 * a * a + b * b;
  }
  return f;
}

double rastrigin(const Genome& x) {
  double f = 10.0 * static_cast<double>(x.size());
  for (double v : x)
    f += v * v - 10.0 * std::cos(2.0 * std::numbers::pi * v);
  return f;
}

// A run of f over box(-3, 7) and the same run stopped as its batch number `at` (from 1) begins;
// the stopping caller then leaves the remaining entries alone, as one abandoning its work would.
struct StoppedRun {
  GaResult reference;
  GaResult partial;
  int batches = 0;  // batch calls of the stopped run
};
StoppedRun stopAtBatch(const GeneticAlgorithm& ga, const Objective& f, int at) {
  StoppedRun out;
  out.reference = ga.run(inOrder(f));
  std::stop_source source;
  const auto evaluate = [&](std::span<const Genome> designs, std::span<double> fitness,
                            std::stop_token stop) {
    if (++out.batches == at)
      source.request_stop();
    for (std::size_t i = 0; i < designs.size() && !stop.stop_requested(); ++i)
      fitness[i] = f(designs[i]);
  };
  out.partial = ga.run(evaluate, {}, source.get_token());
  return out;
}

double maxDistance(const Genome& x, const Genome& optimum) {
  double d = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i)
    d = std::max(d, std::abs(x[i] - optimum[i]));
  return d;
}

// Best fitness of each of seeds 1..10 with the paper's settings over `generations`.
struct Outcome {
  std::vector<double> best;
  std::vector<double> distance;  // max |x_i - x*_i| of the best genome
};
Outcome runSeeds(const Objective& f, const Bounds& bounds, const Genome& optimum, int generations) {
  Outcome out;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    GaSettings s;
    s.generations = generations;
    s.seed = seed;
    const GaResult r = GeneticAlgorithm(bounds, s).run(inOrder(f));
    EXPECT_EQ(r.status, GaStatus::Completed);
    EXPECT_EQ(r.evaluations, 20U + 60U * static_cast<std::size_t>(generations));
    out.best.push_back(r.best_fitness);
    out.distance.push_back(maxDistance(r.best_genome, optimum));
  }
  return out;
}

void expectAllBelow(const std::vector<double>& v, double limit, const char* what) {
  for (std::size_t k = 0; k < v.size(); ++k)
    EXPECT_LT(v[k], limit) << what << ", seed " << k + 1;
}

// GaSettings::initial_genomes: placed first in generation 0, the rest of it the same random
// individuals as without them; with elitism the run's best is never worse than theirs; a genome
// outside the bounds, or as many as the population, is refused.
TEST(GeneticAlgorithm, InitialGenomesStartThePopulation) {
  GaSettings s;
  s.population = 6;
  s.generations = 2;
  s.seed = 7;
  const Bounds bounds = box(-3.0, 7.0);
  const GaResult plain = GeneticAlgorithm(bounds, s).run(inOrder(sphere));
  s.initial_genomes = {Genome{0.5, 0.5, 0.5, 0.5}};
  const GaResult seeded = GeneticAlgorithm(bounds, s).run(inOrder(sphere));
  const std::vector<Genome>& first = seeded.history.front().population;
  EXPECT_NE(std::find(first.begin(), first.end(), s.initial_genomes.front()), first.end());
  for (std::size_t j = 1; j < plain.history.front().population.size(); ++j) {
    const Genome& random = plain.history.front().population[j];
    EXPECT_NE(std::find(first.begin(), first.end(), random), first.end()) << j;
  }
  EXPECT_LE(seeded.best_fitness, sphere(s.initial_genomes.front()));

  GaSettings outside = s;
  outside.initial_genomes = {Genome{0.5, 0.5, 0.5, 8.0}};
  EXPECT_THROW(GeneticAlgorithm(bounds, outside), std::invalid_argument);
  GaSettings too_many = s;
  too_many.initial_genomes.assign(6, Genome(4, 0.0));
  EXPECT_THROW(GeneticAlgorithm(bounds, too_many), std::invalid_argument);
}

// ---- docs/validation.md item 19: known optima, 24020 evaluations (400 generations) ----

TEST(GeneticAlgorithm, SphereReachesItsOptimum) {
  // Bounds [-3, 7]: the optimum is off the centre of the box.
  const auto out = runSeeds(sphere, box(-3.0, 7.0), Genome(4, 0.0), 400);
  expectAllBelow(out.best, 1e-5, "f");
  expectAllBelow(out.distance, 5e-3, "|x - x*|");
}

TEST(GeneticAlgorithm, ShiftedEllipsoidReachesItsOptimum) {
  const auto out = runSeeds(shiftedEllipsoid, box(-5.0, 5.0), kEllipsoidCentre, 400);
  expectAllBelow(out.best, 1e-5, "f");
  expectAllBelow(out.distance, 5e-3, "|x - x*|");
}

TEST(GeneticAlgorithm, RastriginFindsTheGlobalBasin) {
  // Every other local minimum has f >= 0.99; the runs end well inside the global basin.
  const auto out = runSeeds(rastrigin, box(-5.12, 5.12), Genome(4, 0.0), 400);
  expectAllBelow(out.best, 1e-3, "f");
  expectAllBelow(out.distance, 2e-3, "|x - x*|");
}

TEST(GeneticAlgorithm, RosenbrockEntersTheValleyButCreepsAlongIt) {
  // The hard case for fixed step sizes: with 60020 evaluations (1000 generations) every run is
  // below the 3.70 of the 4-variable local minimum near (-1, 1, 1, 1) (the worst ends at 1.05)
  // and four of the ten are within 0.05 of the optimum's value, but none reaches 1e-2: the
  // population creeps along the curved valley (docs/genetic_algorithm.md).
  const auto out = runSeeds(rosenbrock, box(-2.048, 2.048), Genome(4, 1.0), 1000);
  expectAllBelow(out.best, 1.5, "f");
  const auto close =
      std::count_if(out.best.begin(), out.best.end(), [](double f) { return f < 0.05; });
  EXPECT_GE(close, 4);
}

// ---- docs/validation.md item 20: reproducibility ----

// Sphere with failures: NaN where x0 > 2, +infinity where x1 > 2.
double sphereWithFailures(const Genome& x) {
  if (x[0] > 2.0)
    return kNaN;
  if (x[1] > 2.0)
    return kInf;
  return sphere(x);
}

TEST(GeneticAlgorithm, SameSeedIsBitIdenticalInOrderAndShuffledOnTwoThreads) {
  GaSettings s;
  s.seed = 77;
  const GeneticAlgorithm ga(box(-3.0, 7.0), s);
  const GaResult serial = ga.run(inOrder(sphereWithFailures));
  const GaResult parallel = ga.run(shuffledOnTwoThreads(sphereWithFailures));
  expectIdentical(serial, parallel);
  EXPECT_GT(serial.history[0].failed, 0);  // the failures were exercised

  s.seed = 78;
  const GaResult other = GeneticAlgorithm(box(-3.0, 7.0), s).run(inOrder(sphereWithFailures));
  EXPECT_NE(bits(other.history[0].population), bits(serial.history[0].population));
  EXPECT_NE(bits(other.best_genome), bits(serial.best_genome));
}

// ---- bookkeeping ----

TEST(GeneticAlgorithm, DefaultsAreThePapersAndCountGenerationsAndEvaluations) {
  const GaSettings s;
  EXPECT_EQ(s.population, 20);
  EXPECT_EQ(s.generations, 30);
  EXPECT_EQ(s.crossover_rate, 0.5);
  EXPECT_EQ(s.mutation_rate, 0.2);
  EXPECT_EQ(s.tournament_size, 2);
  EXPECT_EQ(s.elitism, 1);
  EXPECT_EQ(s.stall_generations, 0);
  EXPECT_EQ(s.offspringPerPair(), 6);
  EXPECT_EQ(s.pairsPerGeneration(), 10);

  std::vector<std::size_t> batches;
  std::vector<int> observed;
  const auto evaluate = [&](std::span<const Genome> designs, std::span<double> fitness,
                            std::stop_token stop) {
    batches.push_back(designs.size());
    inOrder(sphere)(designs, fitness, stop);
  };
  const GaResult r =
      GeneticAlgorithm(box(-3.0, 7.0), s).run(evaluate, [&](const GenerationReport& g) {
        observed.push_back(g.generation);
      });
  EXPECT_EQ(r.status, GaStatus::Completed);
  EXPECT_STREQ(toString(r.status), "completed");
  ASSERT_EQ(r.history.size(), 31U);
  EXPECT_EQ(r.evaluations, 20U + 30U * 60U);
  ASSERT_EQ(batches.size(), 31U);
  EXPECT_EQ(batches[0], 20U);
  EXPECT_EQ(batches[1], 60U);
  std::vector<int> expected(31);
  std::iota(expected.begin(), expected.end(), 0);
  EXPECT_EQ(observed, expected);
  for (const auto& report : r.history) {
    EXPECT_EQ(report.population.size(), 20U);
    EXPECT_EQ(report.evaluations, 20U + 60U * static_cast<std::size_t>(report.generation));
  }
  EXPECT_EQ(bits(r.population), bits(r.history.back().population));
}

TEST(GeneticAlgorithm, OddPopulationWithoutElitismAndOneOperator) {
  GaSettings s;
  s.population = 21;
  s.elitism = 0;
  s.generations = 5;
  s.operators = {false, false, true};
  EXPECT_EQ(s.offspringPerPair(), 2);
  EXPECT_EQ(s.pairsPerGeneration(), 11);
  const GaResult r = GeneticAlgorithm(box(-1.0, 1.0), s).run(inOrder(sphere));
  EXPECT_EQ(r.evaluations, 21U + 5U * 22U);
  for (const auto& report : r.history)
    EXPECT_EQ(report.population.size(), 21U);
}

TEST(GeneticAlgorithm, ReportsSummariseTheGenerationAndElitesComeFirst) {
  GaSettings s;
  s.elitism = 2;
  s.generations = 15;
  const GaResult r = GeneticAlgorithm(box(-3.0, 7.0), s).run(inOrder(sphereWithFailures));
  double previous_best = kInf;
  for (std::size_t g = 0; g < r.history.size(); ++g) {
    const auto& report = r.history[g];
    double best = kInf, worst = -kInf, sum = 0.0;
    int finite = 0, failed = 0;
    std::size_t best_index = 0;
    for (std::size_t i = 0; i < report.fitness.size(); ++i) {
      const double f = report.fitness[i];
      ASSERT_FALSE(std::isnan(f));
      if (f < best) {
        best = f;
        best_index = i;
      }
      if (std::isinf(f)) {
        ++failed;
      } else {
        ++finite;
        sum += f;
        worst = std::max(worst, f);
      }
    }
    EXPECT_EQ(report.best_fitness, best);
    EXPECT_EQ(report.worst_fitness, worst);
    EXPECT_DOUBLE_EQ(report.mean_fitness, sum / finite);
    EXPECT_EQ(report.failed, failed);
    EXPECT_EQ(report.best_genome, report.population[best_index]);
    EXPECT_LE(report.best_fitness, previous_best);  // elitism: the best never gets worse
    previous_best = report.best_fitness;
    if (g > 0) {
      // The two elites: the two fittest of the previous generation, with their fitness.
      auto order = r.history[g - 1].fitness;
      std::sort(order.begin(), order.end());
      EXPECT_EQ(report.fitness[0], order[0]);
      EXPECT_EQ(report.fitness[1], order[1]);
    }
  }
  EXPECT_EQ(r.best_fitness, r.history.back().best_fitness);
}

// ---- failures ----

TEST(GeneticAlgorithm, InfiniteAndNaNFitnessAreFailuresAndTheRunGoesOn) {
  GaSettings s;
  s.generations = 60;
  s.seed = 5;
  const GaResult r = GeneticAlgorithm(box(-3.0, 7.0), s).run(inOrder(sphereWithFailures));
  EXPECT_EQ(r.status, GaStatus::Completed);
  EXPECT_GT(r.history[0].failed, 0);
  EXPECT_LT(r.best_fitness, 1e-2);
  for (double f : r.fitness)
    EXPECT_FALSE(std::isnan(f));
}

// A generation's report counts the failures of the whole batch it evaluated (failed_candidates),
// not only of the individuals that selection kept (failed): it drops failed offspring.
TEST(GeneticAlgorithm, FailedCandidatesCountTheWholeBatch) {
  GaSettings s;
  s.generations = 10;
  s.seed = 5;
  std::vector<int> batch_failures;
  const BatchEvaluator evaluate = [&](std::span<const Genome> designs, std::span<double> fitness,
                                      std::stop_token) {
    int failed = 0;
    for (std::size_t i = 0; i < designs.size(); ++i) {
      fitness[i] = sphereWithFailures(designs[i]);
      failed += std::isfinite(fitness[i]) ? 0 : 1;
    }
    batch_failures.push_back(failed);
  };
  const GaResult r = GeneticAlgorithm(box(-3.0, 7.0), s).run(evaluate);
  ASSERT_EQ(r.history.size(), batch_failures.size());
  EXPECT_EQ(r.history[0].failed_candidates, r.history[0].failed);  // nothing selected yet
  int candidates = 0, survivors = 0;
  for (std::size_t g = 0; g < r.history.size(); ++g) {
    EXPECT_EQ(r.history[g].failed_candidates, batch_failures[g]) << g;
    if (g > 0) {
      candidates += r.history[g].failed_candidates;
      survivors += r.history[g].failed;
    }
  }
  EXPECT_GT(candidates, survivors);
}

TEST(GeneticAlgorithm, AllFailedAndUnwrittenFitnessIsInfinite) {
  GaSettings s;
  s.generations = 3;
  const auto nothing = [](std::span<const Genome>, std::span<double>, std::stop_token) {};
  for (const BatchEvaluator& evaluate :
       {inOrder([](const Genome&) { return kNaN; }), BatchEvaluator(nothing)}) {
    const GaResult r = GeneticAlgorithm(box(0.0, 1.0), s).run(evaluate);
    EXPECT_EQ(r.status, GaStatus::Completed);
    EXPECT_EQ(r.history.size(), 4U);
    EXPECT_EQ(r.best_fitness, kInf);
    EXPECT_EQ(r.best_genome.size(), 4U);
    for (const auto& report : r.history) {
      EXPECT_EQ(report.failed, 20);
      EXPECT_EQ(report.best_fitness, kInf);
      EXPECT_EQ(report.mean_fitness, kInf);
      EXPECT_EQ(report.worst_fitness, kInf);
    }
  }
}

// ---- termination ----

TEST(GeneticAlgorithm, StallsAfterTheGivenGenerationsWithoutImprovement) {
  GaSettings s;
  s.generations = 100;
  s.stall_generations = 5;
  const GaResult flat =
      GeneticAlgorithm(box(0.0, 1.0), s).run(inOrder([](const Genome&) { return 1.0; }));
  EXPECT_EQ(flat.status, GaStatus::Stalled);
  EXPECT_STREQ(toString(flat.status), "stalled");
  ASSERT_EQ(flat.history.size(), 6U);
  EXPECT_EQ(flat.history.back().generations_without_improvement, 5);
  EXPECT_EQ(flat.evaluations, 20U + 5U * 60U);

  // A staircase improves for a while, then stalls.
  const auto steps = [](const Genome& x) { return std::floor(4.0 * sphere(x)); };
  const GaResult stairs = GeneticAlgorithm(box(-3.0, 7.0), s).run(inOrder(steps));
  EXPECT_EQ(stairs.status, GaStatus::Stalled);
  EXPECT_EQ(stairs.best_fitness, 0.0);
  EXPECT_GT(stairs.history.size(), 6U);
  EXPECT_LT(stairs.history.size(), 101U);
}

TEST(GeneticAlgorithm, StopBeforeTheRunEvaluatesNothing) {
  std::stop_source source;
  source.request_stop();
  int calls = 0;
  const auto evaluate = [&](std::span<const Genome>, std::span<double>, std::stop_token) {
    ++calls;
  };
  const GaResult r =
      GeneticAlgorithm(box(0.0, 1.0), GaSettings{}).run(evaluate, {}, source.get_token());
  EXPECT_EQ(r.status, GaStatus::Stopped);
  EXPECT_STREQ(toString(r.status), "stopped");
  EXPECT_EQ(calls, 0);
  EXPECT_TRUE(r.history.empty());
  EXPECT_TRUE(r.population.empty());
  EXPECT_TRUE(r.best_genome.empty());
  EXPECT_EQ(r.best_fitness, kInf);
  EXPECT_EQ(r.evaluations, 0U);
}

TEST(GeneticAlgorithm, StopInsideABatchReturnsTheLastCompleteGeneration) {
  GaSettings s;
  s.generations = 10;
  // Generation 3 (the fourth batch): stopped before its first evaluation.
  const auto [reference, r, batches] = stopAtBatch(GeneticAlgorithm(box(-3.0, 7.0), s), sphere, 4);
  EXPECT_EQ(r.status, GaStatus::Stopped);
  EXPECT_EQ(batches, 4);
  ASSERT_EQ(r.history.size(), 3U);
  EXPECT_EQ(r.evaluations, 20U + 2U * 60U);
  EXPECT_EQ(bits(r.population), bits(reference.history[2].population));
  EXPECT_EQ(bits(r.best_genome), bits(reference.history[2].best_genome));
  EXPECT_EQ(r.best_fitness, reference.history[2].best_fitness);
}

TEST(GeneticAlgorithm, StopFromAnotherThreadEndsTheBatchInProgress) {
  std::stop_source source;
  std::atomic<bool> waiting = false;
  const auto evaluate = [&](std::span<const Genome> designs, std::span<double> fitness,
                            std::stop_token stop) {
    for (std::size_t i = 0; i < designs.size(); ++i)
      fitness[i] = sphere(designs[i]);
    if (fitness.size() == 60 && !waiting.exchange(true)) {
      // The first offspring batch waits for the stop, as a long evaluation would.
      while (!stop.stop_requested())
        std::this_thread::yield();
    }
  };
  std::jthread stopper([&] {
    while (!waiting)
      std::this_thread::yield();
    source.request_stop();
  });
  const GaResult r =
      GeneticAlgorithm(box(-3.0, 7.0), GaSettings{}).run(evaluate, {}, source.get_token());
  waiting = true;  // lets the stopper finish even if the run never waited
  EXPECT_EQ(r.status, GaStatus::Stopped);
  ASSERT_EQ(r.history.size(), 1U);
  EXPECT_EQ(r.population.size(), 20U);
  EXPECT_EQ(r.best_genome, r.history[0].best_genome);
  EXPECT_EQ(r.evaluations, 20U);
}

TEST(GeneticAlgorithm, ResumeContinuesBitIdentically) {
  GaSettings s;
  s.generations = 12;
  s.seed = 9;
  const GeneticAlgorithm ga(box(-3.0, 7.0), s);
  // Stopped during generation 6 (the seventh batch), then resumed.
  const auto [reference, partial, batches] = stopAtBatch(ga, sphereWithFailures, 7);
  ASSERT_EQ(partial.status, GaStatus::Stopped);
  ASSERT_EQ(partial.history.size(), 6U);
  expectIdentical(ga.resume(partial, inOrder(sphereWithFailures)), reference);

  // From a result rebuilt out of stored reports (what a study database keeps).
  GaResult stored;
  stored.history.assign(reference.history.begin(), reference.history.begin() + 4);
  stored.population = stored.history.back().population;
  stored.fitness = stored.history.back().fitness;
  stored.best_genome = stored.history.back().best_genome;
  stored.best_fitness = stored.history.back().best_fitness;
  stored.evaluations = stored.history.back().evaluations;
  expectIdentical(ga.resume(stored, shuffledOnTwoThreads(sphereWithFailures)), reference);

  // A finished run resumes to itself; a population of the wrong size is refused.
  expectIdentical(ga.resume(reference, inOrder(sphereWithFailures)), reference);
  stored.population.pop_back();
  EXPECT_THROW(ga.resume(stored, inOrder(sphere)), std::invalid_argument);
}

// ---- settings ----

void expectBadSetting(const std::function<void(GaSettings&)>& change, const std::string& field) {
  GaSettings s;
  change(s);
  try {
    s.validate();
    ADD_FAILURE() << field << ": no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("GA settings: " + field + ":"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(GeneticAlgorithm(box(0.0, 1.0), s), std::invalid_argument);
}

TEST(GeneticAlgorithm, BadSettingsAreRefusedNamingTheField) {
  EXPECT_NO_THROW(GaSettings{}.validate());
  expectBadSetting([](GaSettings& s) { s.population = 1; }, "population");
  expectBadSetting([](GaSettings& s) { s.generations = -1; }, "generations");
  expectBadSetting([](GaSettings& s) { s.crossover_rate = 0.0; }, "crossover_rate");
  expectBadSetting([](GaSettings& s) { s.crossover_rate = kNaN; }, "crossover_rate");
  expectBadSetting([](GaSettings& s) { s.mutation_rate = -0.2; }, "mutation_rate");
  expectBadSetting([](GaSettings& s) { s.mutation_rate = kInf; }, "mutation_rate");
  expectBadSetting([](GaSettings& s) { s.operators = {false, false, false}; }, "operators");
  expectBadSetting([](GaSettings& s) { s.tournament_size = 0; }, "tournament_size");
  expectBadSetting([](GaSettings& s) { s.tournament_size = 21; }, "tournament_size");
  expectBadSetting([](GaSettings& s) { s.elitism = -1; }, "elitism");
  expectBadSetting([](GaSettings& s) { s.elitism = 20; }, "elitism");
  expectBadSetting([](GaSettings& s) { s.stall_generations = -3; }, "stall_generations");
  EXPECT_THROW(GeneticAlgorithm(Bounds{{0.0}, {}}, GaSettings{}), std::invalid_argument);
  EXPECT_THROW(GeneticAlgorithm(Bounds{{1.0}, {0.0}}, GaSettings{}), std::invalid_argument);
}

}  // namespace
