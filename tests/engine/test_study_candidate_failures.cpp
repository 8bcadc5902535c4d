// One candidate never ends a study (issue 35, item 4): a design whose evaluation throws from the
// engine (here the static equilibrium of a blade 77 000 times stiffer in flap than the baseline
// does not converge) is a failed candidate with the engine's reason kept, not an exception.
#include <gtest/gtest.h>

#include <cmath>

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
