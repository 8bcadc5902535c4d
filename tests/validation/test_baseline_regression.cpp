// The regression baseline of the shipped rotor as it flies (linear inflow, unsteady
// aerodynamics, propulsive trim at mu = 0.3): a refactoring leaves these figures as they are
// (support/regression_baseline.hpp; the free-wake case is in tests/slow).
#include <gtest/gtest.h>

#include "support/regression_baseline.hpp"

using namespace rotorstudio;

TEST(BaselineRegression, TheShippedRotorWithLinearInflowGivesTheStoredFigures) {
  const auto rotor = test::baselineRotor();
  const auto e = aeroelastic::evaluateRotor(rotor);
  ASSERT_TRUE(e.converged) << e.failure;
  test::expectRegressionBaseline("baseline_linear",
                                 test::regressionFigures(e, test::rotatingFrequencies(rotor)));
}
