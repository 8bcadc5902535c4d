// One candidate never ends a study: a design whose evaluation throws from the
// engine (here the static equilibrium of a blade 77 000 times stiffer in flap than the baseline
// does not converge) is a failed candidate with the engine's reason kept, not an exception. Item
// 5: a candidate beyond the study's budget is a failed candidate; a cancelled one is not cached.
#include <gtest/gtest.h>

#include <cmath>
#include <stop_token>
#include <string>

#include "rotorstudio/study/study_runner.hpp"
#include "support/test_rotors.hpp"

using namespace rotorstudio;

namespace {

study::StudySpec quickStudy() {
  study::StudySpec s;
  s.name = "candidate failures";
  s.rotor = test::baselineRotor();
  s.rotor.analysis.aerodynamics = model::Aerodynamics::QuasiSteady;
  s.variables = study::paperBounds(s.baseline());
  s.variables[0].lower = 1e-9;
  s.variables[0].upper = 1e3;
  s.ga.population = 3;
  s.ga.generations = 1;
  return s;
}

}  // namespace

TEST(StudyCandidateFailures, AnEngineExceptionIsAFailedCandidateWithItsReason) {
  study::StudyRunner runner(quickStudy());
  const model::DesignVector x{818.518, 0.0264904, 0.00547028, 0.9925};
  study::DesignResult r;
  ASSERT_NO_THROW(r = runner.evaluate(x));
  EXPECT_FALSE(r.converged);
  EXPECT_FALSE(r.failure.empty());
  EXPECT_EQ(r.design, x);
  EXPECT_EQ(study::objectiveOf(r, runner.study().objective, runner.baseline().normalized),
            study::kFailedObjective);
  // Stored in the cache as failed: asked again, it is not recomputed.
  bool computed = true;
  EXPECT_EQ(runner.evaluate(x, &computed).failure, r.failure);
  EXPECT_FALSE(computed);
}

// Issue 35 item 5: the study's budget makes a candidate beyond it a failed candidate with the
// reason (the baseline, the run's reference, is evaluated without it), and a stop cancels the
// candidates in flight: their results are not cached, so a resumed run computes them again.
TEST(StudyCandidateFailures, ACandidateBeyondTheStudysBudgetIsAFailedCandidate) {
  study::StudySpec spec = quickStudy();
  spec.budget.response_iterations = 1;
  study::StudyRunner runner(spec);
  ASSERT_TRUE(runner.baseline().converged);
  const model::DesignVector x{0.0115, 0.0268, 0.00615, 1.0};
  const study::DesignResult r = runner.evaluate(x);
  EXPECT_FALSE(r.converged);
  EXPECT_NE(r.failure.find("budget of 1 response iterations is spent"), std::string::npos)
      << r.failure;
}

TEST(StudyCandidateFailures, ACancelledCandidateIsNotCached) {
  study::StudyRunner runner(quickStudy());
  runner.baseline();
  const model::DesignVector x{0.0115, 0.0268, 0.00615, 1.0};
  std::stop_source stop;
  stop.request_stop();
  bool computed = false;
  const study::DesignResult cancelled = runner.evaluate(x, &computed, stop.get_token());
  EXPECT_TRUE(computed);
  EXPECT_FALSE(cancelled.converged);
  EXPECT_EQ(cancelled.failure, "the evaluation was cancelled");
  EXPECT_FALSE(runner.cache()->find(runner.modelKey(), x));
  const study::DesignResult again = runner.evaluate(x, &computed);
  EXPECT_TRUE(computed);
  EXPECT_TRUE(again.converged) << again.failure;
}
