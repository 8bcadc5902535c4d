// Issue 35 item 5 (docs/evaluation.md, "Budget"): an evaluation within its budget is unchanged;
// one beyond its response iterations or its wall-clock cap is a failed evaluation with the
// reason; a requested stop cancels it (EvaluationCancelled, no result).
#include <gtest/gtest.h>

#include <stop_token>
#include <string>

#include "rotorstudio/aeroelastic/rotor_evaluation.hpp"
#include "support/test_rotors.hpp"

using namespace rotorstudio;

namespace {

model::RotorSpec quickRotor() {
  model::RotorSpec rotor = test::baselineRotor();
  rotor.analysis.aerodynamics = model::Aerodynamics::QuasiSteady;
  return rotor;
}

}  // namespace

TEST(EvaluationBudget, AnEvaluationWithinItsBudgetIsUnchangedAndOneIterationLessFails) {
  const model::RotorSpec rotor = quickRotor();
  const auto free = aeroelastic::evaluateRotor(rotor);
  ASSERT_TRUE(free.converged) << free.failure;
  ASSERT_GT(free.response_iterations, 1);
  aeroelastic::EvaluationOptions options;
  options.budget.response_iterations = free.response_iterations;
  const auto within = aeroelastic::evaluateRotor(rotor, options);
  ASSERT_TRUE(within.converged) << within.failure;
  EXPECT_FALSE(within.over_budget);
  EXPECT_EQ(within.response_iterations, free.response_iterations);
  EXPECT_EQ(within.trim.controls.theta0, free.trim.controls.theta0);
  EXPECT_EQ(within.vibratory.normalized, free.vibratory.normalized);

  options.budget.response_iterations = free.response_iterations - 1;
  const auto beyond = aeroelastic::evaluateRotor(rotor, options);
  EXPECT_FALSE(beyond.converged);
  EXPECT_TRUE(beyond.over_budget);
  EXPECT_NE(beyond.failure.find("budget of " + std::to_string(free.response_iterations - 1) +
                                " response iterations is spent"),
            std::string::npos)
      << beyond.failure;
}

TEST(EvaluationBudget, AWallClockCapEndsTheEvaluation) {
  aeroelastic::EvaluationOptions options;
  options.budget.wall_s = 1e-9;
  const auto e = aeroelastic::evaluateRotor(quickRotor(), options);
  EXPECT_FALSE(e.converged);
  EXPECT_TRUE(e.over_budget);
  EXPECT_NE(e.failure.find("wall-clock cap of 1e-09 s is spent"), std::string::npos) << e.failure;
}

TEST(EvaluationBudget, ARequestedStopCancelsTheEvaluation) {
  std::stop_source stop;
  stop.request_stop();
  aeroelastic::EvaluationOptions options;
  options.budget.stop = stop.get_token();
  EXPECT_THROW(aeroelastic::evaluateRotor(quickRotor(), options), aeroelastic::EvaluationCancelled);
}
