// Sensitivities of the 4/rev hub loads and the objectives to the design variables
// (study::designSensitivities): at the shipped rotor's baseline, every derivative whose
// elasticity (x / f df/dx) exceeds 0.01 agrees with its step-halving estimate within 1 %, and
// the min-max objective's derivative is the mean of the one-sided ones of its six tied loads'.
#include <gtest/gtest.h>

#include <cmath>

#include "rotorstudio/aeroelastic/rotor_evaluation.hpp"
#include "rotorstudio/model/design_vector.hpp"
#include "rotorstudio/optim/objectives.hpp"
#include "rotorstudio/study/design_sensitivity.hpp"
#include "support/test_rotors.hpp"

using namespace rotorstudio;

TEST(DesignSensitivity, TheBaselinesDerivativesAgreeWithStepHalving) {
  const model::RotorSpec rotor = test::baselineRotor();
  const model::DesignVector x = model::baselineDesign(rotor);
  const aeroelastic::Evaluation baseline = aeroelastic::evaluateRotor(rotor);
  ASSERT_TRUE(baseline.converged);
  const study::DesignSensitivities s =
      study::designSensitivities(rotor, x, baseline.vibratory.normalized);
  EXPECT_NEAR(s.relative_step, 2.154e-3, 1e-6);
  const loads::LoadVector& f = s.design.normalized;
  int checked = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    const study::VariableSensitivity& v = s.variables[i];
    EXPECT_DOUBLE_EQ(v.value, x.asArray()[i]);
    const auto check = [&](const study::Derivative& d, double value, const char* what) {
      if (std::abs(d.half * v.value / value) <= 0.01)
        return;
      ++checked;
      EXPECT_NEAR(d.h, d.half, 0.01 * std::abs(d.half))
          << model::kDesignVariableNames[i] << ", " << what;
    };
    for (std::size_t k = 0; k < 6; ++k)
      check(v.loads[k], f[k], loads::kLoadNames[k]);
    check(v.euclidean, optim::euclideanObjective(f), "euclidean");
    // All six loads tie at the baseline (min-max 1): the central difference of the maximum is
    // the mean of its slopes up (the largest load derivative) and down (the smallest).
    double largest = -INFINITY, smallest = INFINITY;
    for (std::size_t k = 0; k < 6; ++k) {
      largest = std::max(largest, v.loads[k].half / baseline.vibratory.normalized[k]);
      smallest = std::min(smallest, v.loads[k].half / baseline.vibratory.normalized[k]);
    }
    EXPECT_NEAR(v.minmax.half, 0.5 * (largest + smallest), 0.02 * std::abs(largest - smallest))
        << model::kDesignVariableNames[i];
  }
  EXPECT_GE(checked, 24);  // of the 28: the four variables' six loads and the Euclidean norm
}
