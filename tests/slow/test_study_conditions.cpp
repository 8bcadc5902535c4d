// A study over several flight conditions (docs/validation.md item 27): a two-condition objective
// is the weighted sum of the two single-condition studies' objectives, each over its baseline's,
// for the baseline and for another design; a one-condition list at the rotor's own condition is
// today's study bit for bit (the same generations, fitness and best); and a run's other
// conditions' evaluations are stored in its session, so that a resumed run computes none again.
#include <gtest/gtest.h>

#include <filesystem>

#include "rotorstudio/database/session.hpp"
#include "rotorstudio/study/study_file.hpp"
#include "rotorstudio/study/study_runner.hpp"
#include "rotorstudio/study/study_service.hpp"
#include "support/source_resources.hpp"

using namespace rotorstudio;

namespace {

// Case II with quasi-steady airloads, EIy and GJ free, a small GA.
study::StudySpec smallCaseTwo() {
  study::StudySpec s = study::presetStudy(2, test::findSourceResource);
  s.rotor.analysis.aerodynamics = model::Aerodynamics::QuasiSteady;
  s.variables[1].active = false;
  s.variables[3].active = false;
  s.ga.population = 4;
  s.ga.generations = 1;
  s.ga.seed = 11;
  s.threads = 2;
  return s;
}

}  // namespace

TEST(StudyConditions, TwoConditionsAreTheWeightedSumOfEachAloneOverItsBaseline) {
  study::StudySpec two = smallCaseTwo();
  const double ct = two.rotor.flight.ct_over_sigma;
  two.conditions = {{0.3, ct, 0.7}, {0.2, ct, 0.3}};
  study::StudyRunner both(two);
  study::StudyRunner first(study::conditionStudy(two, 0)), second(study::conditionStudy(two, 1));
  model::DesignVector x = two.baseline();
  x.EIy *= 1.1;
  x.GJ *= 0.95;
  // Min-max: each condition's baseline has J = 1 exactly.
  const double expected = 0.7 * first.objective(x) + 0.3 * second.objective(x);
  EXPECT_EQ(both.objective(x), expected);
  EXPECT_NE(first.objective(x), second.objective(x));  // the conditions differ
  EXPECT_EQ(both.objective(two.baseline()), 0.7 + 0.3);
  // The primary condition's loads are the run's.
  EXPECT_EQ(both.evaluate(x).normalized, first.evaluate(x).normalized);
  EXPECT_EQ(both.modelKey(), first.modelKey());
  // The worst of them instead.
  two.combine = study::ConditionCombination::Worst;
  study::StudyRunner worst(two);
  EXPECT_EQ(worst.objective(x), std::max(first.objective(x), second.objective(x)));
}

TEST(StudyConditions, OneConditionAtTheRotorsOwnIsTodaysStudyBitForBit) {
  const study::StudySpec today = smallCaseTwo();
  study::StudySpec listed = today;
  listed.conditions = {{today.rotor.flight.advance_ratio, today.rotor.flight.ct_over_sigma, 1.0}};
  const study::StudyResult a = study::StudyRunner(today).run();
  study::StudyRunner runner(listed);
  const study::StudyResult b = runner.run();
  EXPECT_EQ(runner.modelKey(), study::StudyRunner(today).modelKey());
  ASSERT_EQ(a.history.size(), b.history.size());
  for (std::size_t g = 0; g < a.history.size(); ++g) {
    EXPECT_EQ(a.history[g].report.population, b.history[g].report.population) << g;
    EXPECT_EQ(a.history[g].report.fitness, b.history[g].report.fitness) << g;
  }
  EXPECT_EQ(a.best.design, b.best.design);
  EXPECT_EQ(a.best_objective, b.best_objective);
  EXPECT_EQ(a.baseline_objective, b.baseline_objective);
}

TEST(StudyConditions, TheOtherConditionsEvaluationsAreStoredWithTheRun) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "rotorstudio-study-conditions";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  study::StudySpec two = smallCaseTwo();
  two.conditions = {{0.3, two.rotor.flight.ct_over_sigma, 1.0},
                    {0.2, two.rotor.flight.ct_over_sigma, 1.0}};
  auto session = database::Session::create(dir / "two.rotorstudy", two);
  const study::RunOutcome outcome = study::StudyService(session).start(two, {});
  study::EvaluationCache cache;
  session.loadCache(cache);
  study::StudyRunner primary(study::conditionStudy(two, 0)), other(study::conditionStudy(two, 1));
  std::size_t at_primary = 0, at_other = 0;
  for (const study::StudyProgress& p : outcome.result.history) {
    for (const study::DesignResult& r : p.batch) {
      at_primary += cache.contains(primary.modelKey(), r.design) ? 1u : 0u;
      at_other += cache.contains(other.modelKey(), r.design) ? 1u : 0u;
    }
  }
  EXPECT_GT(at_primary, 0u);
  EXPECT_EQ(at_other, at_primary);
}
