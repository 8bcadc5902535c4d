// The study runner on real aeroelastic evaluations (label `slow`): bit-identical runs for one and
// two threads (docs/validation.md item 20), the cache serving repeated designs, a stop request
// ending a run with a valid partial result, and a short case-II run (min-max, linear inflow) that
// reduces every 4/rev hub load below the baseline; CMA-ES and DE runs resumed from a session
// equal to their uninterrupted runs.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stop_token>

#include "rotorstudio/database/session.hpp"
#include "rotorstudio/study/study_file.hpp"
#include "rotorstudio/study/study_runner.hpp"
#include "rotorstudio/study/study_service.hpp"
#include "support/source_resources.hpp"

using namespace rotorstudio;

namespace {

// Case II reduced: two active variables, a small population, quasi-steady airloads (fast).
study::StudySpec smallStudy(int threads) {
  study::StudySpec s = study::presetStudy(2, test::findSourceResource);
  s.rotor.analysis.aerodynamics = model::Aerodynamics::QuasiSteady;
  s.variables[2].active = false;
  s.variables[3].active = false;
  s.ga.population = 4;
  s.ga.generations = 1;
  s.ga.seed = 7;
  s.threads = threads;
  return s;
}

}  // namespace

TEST(StudyRunner, SameRunForOneAndTwoThreads) {
  study::StudyRunner one(smallStudy(1)), two(smallStudy(2));
  const study::StudyResult a = one.run(), b = two.run();
  ASSERT_EQ(a.history.size(), 2u);
  ASSERT_EQ(b.history.size(), 2u);
  for (std::size_t g = 0; g < a.history.size(); ++g) {
    EXPECT_EQ(a.history[g].report.population, b.history[g].report.population) << g;
    EXPECT_EQ(a.history[g].report.fitness, b.history[g].report.fitness) << g;
  }
  EXPECT_EQ(a.ga.best_genome, b.ga.best_genome);
  EXPECT_EQ(a.best_objective, b.best_objective);
  EXPECT_TRUE(std::isfinite(a.best_objective));
  EXPECT_LE(a.best_objective, a.history.front().best_objective);
}

TEST(StudyRunner, CacheServesRepeatedDesigns) {
  study::StudyRunner runner(smallStudy(1));
  const model::DesignVector x{0.0120, 0.0250, 0.00615, 1.0};
  const study::DesignResult first = runner.evaluate(x);
  const std::size_t hits = runner.cache()->hits(), size = runner.cache()->size();
  const study::DesignResult again = runner.evaluate(x);
  EXPECT_EQ(runner.cache()->hits(), hits + 1);
  EXPECT_EQ(runner.cache()->size(), size);
  EXPECT_EQ(again.normalized, first.normalized);
  EXPECT_TRUE(first.converged) << first.failure;
}

TEST(StudyRunner, StopEndsTheRunWithTheLastCompleteGeneration) {
  study::StudySpec s = smallStudy(2);
  s.ga.generations = 20;
  study::StudyRunner runner(s);
  std::stop_source stop;
  const study::StudyResult r = runner.run(
      [&stop](const study::StudyProgress& p) {
        if (p.generation == 1)
          stop.request_stop();
      },
      stop.get_token());
  EXPECT_EQ(r.ga.status, optim::GaStatus::Stopped);
  ASSERT_EQ(r.history.size(), 2u);  // generations 0 and 1
  EXPECT_EQ(r.ga.population.size(), 4u);
  EXPECT_TRUE(std::isfinite(r.best_objective));
  EXPECT_EQ(r.best.design, runner.space().design(r.ga.best_genome));
}

TEST(StudyRunner, ShortCaseTwoRunReducesEveryLoad) {
  study::StudySpec s = study::presetStudy(2, test::findSourceResource);
  s.ga.population = 10;
  s.ga.generations = 8;
  s.ga.seed = 2;
  s.threads = 2;
  study::StudyRunner runner(s);
  const study::StudyResult r = runner.run();
  EXPECT_EQ(r.ga.status, optim::GaStatus::Completed);
  EXPECT_DOUBLE_EQ(r.baseline_objective, 1.0);
  EXPECT_LT(r.best_objective, 1.0);
  for (std::size_t i = 0; i < 6; ++i)
    EXPECT_GT(r.reduction_percent[i], 0.0) << loads::kLoadNames[i];
  std::printf("case II, population 10, 8 generations: min-max %.4f, design [%.5g %.5g %.5g %.4g]\n",
              r.best_objective, r.best.design.EIy, r.best.design.EIz, r.best.design.GJ,
              r.best.design.mass);
}

TEST(StudyRunner, AReopenedSessionGivesTheRunsReductions) {
  // The session keeps the baseline's loads with the run, so a reopened run's reductions (the
  // GUI's bars) are those the run reported.
  const auto path = std::filesystem::temp_directory_path() / "rotorstudio_reductions.rotorstudy";
  std::filesystem::remove(path);
  long long id = 0;
  study::StudyResult result;
  {
    auto session = database::Session::create(path, smallStudy(1));
    study::RunOutcome outcome = study::StudyService(session).start(smallStudy(1));
    id = outcome.run_id;
    result = std::move(outcome.result);
  }
  auto reopened = database::Session::open(path);
  const auto reduction = reopened.bestReduction(id);
  ASSERT_TRUE(reduction.has_value());
  for (std::size_t i = 0; i < 6; ++i)
    EXPECT_DOUBLE_EQ((*reduction)[i], result.reduction_percent[i]) << i;
  // Replaying the finished run keeps its history: totals, not the replay's own zero and seconds.
  study::StudyService(reopened).resume(id, std::nullopt, 1);
  const database::RunRecord after = reopened.run(id);
  EXPECT_EQ(after.computed, static_cast<long long>(result.computed));
  EXPECT_GE(after.wall_s, result.wall_s);
  std::filesystem::remove(path);
}

TEST(StudyRunner, PagmoRunsResumedFromTheirSessionEqualTheUninterruptedRun) {
  // CMA-ES and DE on the reduced case II: the session stores the optimizer with the run, and a
  // run stopped after generation 1 and resumed (by replay) ends as the uninterrupted run.
  const auto path = std::filesystem::temp_directory_path() / "rotorstudio_pagmo.rotorstudy";
  for (const auto kind : {optim::OptimizerKind::Cmaes, optim::OptimizerKind::De}) {
    study::StudySpec s = smallStudy(2);
    s.optimizer = kind;
    s.ga.population = kind == optim::OptimizerKind::Cmaes ? 5 : 7;
    s.ga.generations = 3;
    const study::StudyResult whole = study::StudyRunner(s).run();
    EXPECT_EQ(whole.ga.evaluations, static_cast<std::size_t>(4 * s.ga.population));
    EXPECT_LE(whole.best_objective, 1.0);  // the baseline is in the initial population
    std::filesystem::remove(path);
    auto session = database::Session::create(path, s);
    std::stop_source stop;
    const study::RunOutcome stopped = study::StudyService(session).start(
        s, study::RunCallbacks([&stop](const study::StudyProgress& p) {
          if (p.generation == 1)
            stop.request_stop();
        }),
        stop.get_token());
    EXPECT_EQ(stopped.result.ga.status, optim::GaStatus::Stopped);
    EXPECT_EQ(session.runStudy(stopped.run_id).optimizer, kind);
    const study::RunOutcome resumed =
        study::StudyService(session).resume(stopped.run_id, std::nullopt, 1);
    EXPECT_EQ(resumed.result.ga.status, optim::GaStatus::Completed);
    EXPECT_EQ(resumed.result.ga.best_genome, whole.ga.best_genome);
    EXPECT_EQ(resumed.result.best_objective, whole.best_objective);
    ASSERT_EQ(resumed.result.history.size(), whole.history.size());
    for (std::size_t g = 0; g < whole.history.size(); ++g) {
      EXPECT_EQ(resumed.result.history[g].report.population, whole.history[g].report.population);
      EXPECT_EQ(resumed.result.history[g].report.fitness, whole.history[g].report.fitness);
    }
    // Computed: the stopped part's, then only what it had not (the replay serves the rest).
    EXPECT_EQ(resumed.result.computed, whole.computed);
    EXPECT_EQ(session.generations(stopped.run_id).size(), whole.history.size());
  }
  std::filesystem::remove(path);
}
