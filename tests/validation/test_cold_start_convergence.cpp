// Issue 35 item 6 (docs/validation.md, "Breaking it"): interior designs of the paper's bounds
// (low GJ, high mass, near the optima) converge from rest, to the trim a warm-started evaluation
// (from the baseline's converged state, as an optimizer's next candidate) reaches. Before, both
// designs below failed cold with "the periodic response did not converge at the start": the
// first FET Jacobian from rest leaves out the unsteady memory's tangents
// (FetOptions::first_jacobian_memory_tangents), and at these designs the corrections it gave grew
// (by 2.3 and 11.5 times) where the modified Newton iteration kept it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "rotorstudio/aeroelastic/rotor_evaluation.hpp"
#include "rotorstudio/model/design_vector.hpp"
#include "support/test_rotors.hpp"

using namespace rotorstudio;

TEST(ColdStart, InteriorDesignsConvergeFromRestToTheWarmStartedTrim) {
  const model::RotorSpec baseline = test::baselineRotor();
  const auto start = aeroelastic::evaluateRotor(baseline);
  ASSERT_TRUE(start.converged) << start.failure;
  ASSERT_TRUE(start.warm_start);
  for (const char* design : {"0.009167566242278168,0.033976012670580216,0.004346776776608312,"
                             "1.0983604833589746",
                             "0.008061049454071151,0.030368002505282675,0.005943425095254251,"
                             "0.8008306391254753"}) {
    const model::RotorSpec rotor =
        model::applyDesign(baseline, model::parseDesign(design, "test"), "test");
    const auto cold = aeroelastic::evaluateRotor(rotor);
    ASSERT_TRUE(cold.converged) << design << ": " << cold.failure;
    aeroelastic::EvaluationOptions options;
    options.warm_start = start.warm_start;
    const auto warm = aeroelastic::evaluateRotor(rotor, options);
    ASSERT_TRUE(warm.converged) << design << ": " << warm.failure;
    // Both trims to 1e-8 of the weight: the controls agree far below a thousandth of a degree.
    EXPECT_NEAR(cold.trim.controls.theta0, warm.trim.controls.theta0, 1e-6) << design;
    EXPECT_NEAR(cold.trim.controls.theta1c, warm.trim.controls.theta1c, 1e-6) << design;
    EXPECT_NEAR(cold.trim.controls.theta1s, warm.trim.controls.theta1s, 1e-6) << design;
    for (std::size_t i = 0; i < 6; ++i) {
      const double a = cold.vibratory.normalized[i], b = warm.vibratory.normalized[i];
      EXPECT_NEAR(a, b, 1e-4 * std::max(a, b)) << design << " load " << i;
    }
  }
}
