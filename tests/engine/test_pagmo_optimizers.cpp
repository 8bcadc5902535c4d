// The pagmo optimizers (pagmo_optimizers.hpp): CMA-ES and SaDE on the shifted sphere and
// ellipsoid of docs/validation.md item 19 (the thresholds are what they reach for these seeds:
// docs/optimizers.md); every generation one batch of `population` candidates and nothing
// evaluated alone; bit-identical runs in order or shuffled over two threads, another seed another
// run; resume by replay equal to the uninterrupted run; stop; the initial genomes; failed
// evaluations; settings validation.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <stdexcept>
#include <vector>

#include "rotorstudio/optim/pagmo_optimizers.hpp"
#include "support/optimizer_batches.hpp"

namespace {

using namespace rotorstudio::optim;
using namespace rotorstudio::test;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr OptimizerKind kKinds[] = {OptimizerKind::Cmaes, OptimizerKind::De};

// The sphere centred at (1, -2, 0.5, 3), off the centre of box(-3, 7).
double shiftedSphere(const Genome& x) {
  const Genome c = {1.0, -2.0, 0.5, 3.0};
  double f = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i)
    f += (x[i] - c[i]) * (x[i] - c[i]);
  return f;
}

GaSettings common(int generations, std::uint64_t seed) {
  GaSettings s;
  s.population = 20;
  s.generations = generations;
  s.seed = seed;
  return s;
}

GaResult run(OptimizerKind kind, const GaSettings& s, const BatchEvaluator& evaluate,
             const GenerationObserver& observe = {}, std::stop_token stop = {}) {
  return runPagmoOptimizer(kind, box(-3.0, 7.0), s, PagmoSettings{}, evaluate, observe,
                           std::move(stop));
}

const char* name(OptimizerKind kind) {
  return kOptimizerNames[static_cast<std::size_t>(kind)];
}

// The best fitness each reaches on the shifted sphere in 20 + 60 x 20 = 1220 evaluations for
// seeds 1..5 (measured: CMA-ES 6e-12 to 1e-10, SaDE 3e-6 to 2e-5; the paper's GA needs 14 960
// evaluations for 1e-6, docs/genetic_algorithm.md).
double sphereLimit(OptimizerKind kind) {
  return kind == OptimizerKind::Cmaes ? 1e-9 : 1e-4;
}

TEST(PagmoOptimizers, ReachTheShiftedSphereOptimumForEverySeed) {
  for (const OptimizerKind kind : kKinds) {
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      const GaResult r = run(kind, common(60, seed), inOrder(shiftedSphere));
      EXPECT_EQ(r.status, GaStatus::Completed);
      EXPECT_LT(r.best_fitness, sphereLimit(kind)) << name(kind) << ", seed " << seed;
      EXPECT_DOUBLE_EQ(r.best_fitness, shiftedSphere(r.best_genome));
    }
  }
}

TEST(PagmoOptimizers, EvaluateEachGenerationAsOneBatchOfThePopulation) {
  for (const OptimizerKind kind : kKinds) {
    std::vector<std::size_t> batches;
    const auto inner = inOrder(shiftedSphere);
    const BatchEvaluator counting = [&](std::span<const Genome> d, std::span<double> f,
                                        std::stop_token t) {
      batches.push_back(d.size());
      inner(d, f, t);
    };
    std::vector<std::size_t> reported;
    const GaResult r = run(kind, common(7, 1), counting,
                           [&](const GenerationReport& g) { reported.push_back(g.evaluations); });
    EXPECT_EQ(batches, std::vector<std::size_t>(8, 20)) << name(kind);
    EXPECT_EQ(r.evaluations, 160U);
    ASSERT_EQ(r.history.size(), 8U);
    for (std::size_t g = 0; g < 8; ++g) {
      EXPECT_EQ(r.history[g].generation, static_cast<int>(g));
      EXPECT_EQ(reported[g], 20 * (g + 1));
      EXPECT_EQ(r.history[g].population.size(), 20U);
      // The best ever seen: never worse than the generation before.
      if (g > 0) {
        EXPECT_LE(r.history[g].best_fitness, r.history[g - 1].best_fitness);
      }
    }
  }
}

TEST(PagmoOptimizers, AreBitIdenticalInOrderOrShuffledOverTwoThreads) {
  for (const OptimizerKind kind : kKinds) {
    const GaResult a = run(kind, common(15, 3), inOrder(shiftedSphere));
    const GaResult b = run(kind, common(15, 3), shuffledOnTwoThreads(shiftedSphere));
    expectIdentical(a, b);
    const GaResult other = run(kind, common(15, 4), inOrder(shiftedSphere));
    EXPECT_NE(bits(a.best_genome), bits(other.best_genome)) << name(kind);
  }
}

// Resume by replay: a run stopped after generation 5, replayed with its evaluations served from a
// cache, equals the uninterrupted run, and computes only what the stopped run had not.
TEST(PagmoOptimizers, ResumeByReplayEqualsTheUninterruptedRun) {
  for (const OptimizerKind kind : kKinds) {
    const GaResult whole = run(kind, common(12, 5), inOrder(shiftedSphere));
    std::map<std::vector<std::uint64_t>, double> cache;
    std::size_t computed = 0;
    const BatchEvaluator cached = [&](std::span<const Genome> d, std::span<double> f,
                                      std::stop_token) {
      for (std::size_t i = 0; i < d.size(); ++i) {
        const auto key = bits(d[i]);
        const auto found = cache.find(key);
        if (found != cache.end()) {
          f[i] = found->second;
          continue;
        }
        ++computed;
        f[i] = cache[key] = shiftedSphere(d[i]);
      }
    };
    std::stop_source source;
    const GaResult stopped = run(
        kind, common(12, 5), cached,
        [&](const GenerationReport& g) {
          if (g.generation == 5)
            source.request_stop();
        },
        source.get_token());
    EXPECT_EQ(stopped.status, GaStatus::Stopped);
    ASSERT_EQ(stopped.history.size(), 6U);
    const std::size_t before = computed;
    EXPECT_EQ(before, 120U);
    const GaResult resumed = run(kind, common(12, 5), cached);
    expectIdentical(resumed, whole);
    EXPECT_EQ(computed - before, 20U * 7U) << name(kind);
  }
}

TEST(PagmoOptimizers, StopInsideABatchKeepsTheLastCompleteGeneration) {
  for (const OptimizerKind kind : kKinds) {
    std::stop_source source;
    int calls = 0;
    const BatchEvaluator stopping = [&](std::span<const Genome> d, std::span<double> f,
                                        std::stop_token t) {
      if (++calls == 4)
        source.request_stop();
      for (std::size_t i = 0; i < d.size() && !t.stop_requested(); ++i)
        f[i] = shiftedSphere(d[i]);
    };
    const GaResult r = run(kind, common(10, 1), stopping, {}, source.get_token());
    EXPECT_EQ(r.status, GaStatus::Stopped);
    EXPECT_EQ(r.history.size(), 3U);
    EXPECT_EQ(r.evaluations, 60U);
    std::stop_source before;
    before.request_stop();
    const GaResult none = run(kind, common(10, 1), inOrder(shiftedSphere), {}, before.get_token());
    EXPECT_EQ(none.status, GaStatus::Stopped);
    EXPECT_TRUE(none.history.empty());
    EXPECT_TRUE(none.best_genome.empty());
  }
}

TEST(PagmoOptimizers, StartFromTheInitialGenomesAndTheGasRandomOnes) {
  GaSettings s = common(0, 9);
  s.initial_genomes = {Genome{1.0, -2.0, 0.5, 3.0}};
  GaSettings plain = common(0, 9);
  for (const OptimizerKind kind : kKinds) {
    const GaResult r = run(kind, s, inOrder(shiftedSphere));
    const GaResult p = run(kind, plain, inOrder(shiftedSphere));
    ASSERT_EQ(r.population.size(), 20U);
    EXPECT_EQ(r.population[0], s.initial_genomes[0]);
    EXPECT_EQ(r.best_fitness, 0.0);
    for (std::size_t j = 1; j < 20; ++j)
      EXPECT_EQ(r.population[j], p.population[j]);
  }
}

TEST(PagmoOptimizers, GoOnPastFailedAndNanEvaluations) {
  // Half of the box fails (+infinity), a strip gives NaN: both count as +infinity.
  const Objective f = [](const Genome& x) {
    if (x[0] > 4.0)
      return kInf;
    if (x[1] > 6.0)
      return std::numeric_limits<double>::quiet_NaN();
    return shiftedSphere(x);
  };
  for (const OptimizerKind kind : kKinds) {
    const GaResult r = run(kind, common(20, 2), inOrder(f));
    EXPECT_EQ(r.status, GaStatus::Completed);
    EXPECT_TRUE(std::isfinite(r.best_fitness));
    EXPECT_LT(r.best_fitness, 0.1) << name(kind);
    int failed = 0;
    for (const auto& g : r.history)
      failed += g.failed_candidates;
    EXPECT_GT(failed, 0);
  }
}

TEST(PagmoOptimizers, StallEndsARunWhoseBestDoesNotImprove) {
  GaSettings s = common(50, 1);
  s.stall_generations = 3;
  for (const OptimizerKind kind : kKinds) {
    const GaResult r = run(kind, s, inOrder([](const Genome&) { return 1.0; }));
    EXPECT_EQ(r.status, GaStatus::Stalled);
    EXPECT_EQ(r.history.size(), 4U);
  }
}

// A collapsed population (here at once: every fitness equal) is followed by a restart: a new
// population from Rng::stream(seed, generation, j), evaluated as one batch; with the tolerance 0
// pagmo goes on from the collapsed one.
TEST(PagmoOptimizers, RestartAfterTheirPopulationCollapsed) {
  const Objective flat = [](const Genome&) { return 1.0; };
  PagmoSettings same_size;
  same_size.restart_growth = 1;
  for (const OptimizerKind kind : kKinds) {
    const GaResult r =
        runPagmoOptimizer(kind, box(-3.0, 7.0), common(2, 6), same_size, inOrder(flat));
    ASSERT_EQ(r.history.size(), 3U);
    EXPECT_EQ(r.evaluations, 60U);
    for (std::size_t j = 0; j < 20; ++j) {
      Rng rng = Rng::stream(6, 1, j);
      EXPECT_EQ(r.history[1].population[j], randomGenome(box(-3.0, 7.0), rng)) << name(kind);
    }
    PagmoSettings never;
    never.restart_tolerance = 0.0;
    const GaResult plain =
        runPagmoOptimizer(kind, box(-3.0, 7.0), common(2, 6), never, inOrder(flat));
    Rng rng = Rng::stream(6, 1, 0);
    EXPECT_NE(plain.history[1].population[0], randomGenome(box(-3.0, 7.0), rng)) << name(kind);
  }
}

// With restart_growth 2 (IPOP) each restart's population is twice the last one's, and the run
// ends once the next batch would exceed its budget of (generations + 1) x population evaluations.
TEST(PagmoOptimizers, AGrowingRestartDoublesThePopulationWithinTheBudget) {
  const Objective flat = [](const Genome&) { return 1.0; };
  const PagmoSettings ipop;  // the default
  ASSERT_EQ(ipop.restart_growth, 2);
  for (const OptimizerKind kind : kKinds) {
    const GaResult r = runPagmoOptimizer(kind, box(-3.0, 7.0), common(6, 6), ipop, inOrder(flat));
    EXPECT_EQ(r.status, GaStatus::Completed) << name(kind);
    ASSERT_EQ(r.history.size(), 3U)
        << name(kind);  // 20 + 40 + 80 = 140 = 7 x 20; 160 more won't fit
    EXPECT_EQ(r.history[1].population.size(), 40U);
    EXPECT_EQ(r.history[2].population.size(), 80U);
    EXPECT_EQ(r.evaluations, 140U);
  }
}

TEST(PagmoOptimizers, RefuseBadSettings) {
  const auto refuses = [](OptimizerKind kind, const GaSettings& s, const PagmoSettings& p,
                          const char* field) {
    try {
      validatePagmoSettings(kind, s, p);
      ADD_FAILURE() << "accepted bad " << field;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  GaSettings small = common(5, 1);
  small.population = 4;
  refuses(OptimizerKind::Cmaes, small, {}, "population");
  small.population = 6;
  EXPECT_NO_THROW(validatePagmoSettings(OptimizerKind::Cmaes, small, {}));
  refuses(OptimizerKind::De, small, {}, "population");
  refuses(OptimizerKind::Cmaes, common(5, 1), {0.0, 2}, "sigma0");
  refuses(OptimizerKind::Cmaes, common(5, 1), {1.5, 2}, "sigma0");
  refuses(OptimizerKind::De, common(5, 1), {0.3, 19}, "variant");
  refuses(OptimizerKind::De, common(5, 1), {0.3, 2, -1.0}, "restart_tolerance");
  refuses(OptimizerKind::Cmaes, common(5, 1), {0.3, 2, 1e-4, 0}, "restart_growth");
  refuses(OptimizerKind::PaperGa, common(5, 1), {}, "kind");
  GaSettings outside = common(5, 1);
  outside.initial_genomes = {Genome{8.0, 0.0, 0.0, 0.0}};
  EXPECT_THROW(run(OptimizerKind::Cmaes, outside, inOrder(shiftedSphere)), std::invalid_argument);
}

}  // namespace
