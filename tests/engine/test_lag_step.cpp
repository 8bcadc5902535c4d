// The indicial model's lag step (lag_step.hpp) against libm's exp and expm1.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "rotorstudio/aero/lag_step.hpp"

namespace {

using rotorstudio::aero::detail::lagStep;

// The largest relative errors over z in [0, e^10]: dense below 1 (the series and its end at
// 0.5), then geometric far past the underflow of exp(-z) (above 708 the decay is compared with
// the smallest normal double only).
TEST(LagStep, AgreesWithLibmToAFewUlp) {
  double decay_error = 0.0, ramp_error = 0.0;
  for (int i = 0; i <= 200000; ++i) {
    const double z = i < 100000 ? 1e-5 * i : std::exp(1e-4 * (i - 100000));
    const auto l = lagStep(z);
    const double decay = std::exp(-z);
    const double ramp = z > 0.0 ? -std::expm1(-z) / z : 1.0;
    if (z <= 708.0)
      decay_error = std::max(decay_error, std::abs(l.decay - decay) / decay);
    else  // about the smallest normal double, or 0
      EXPECT_LE(l.decay, 4.0 * std::numeric_limits<double>::min()) << z;
    ramp_error = std::max(ramp_error, std::abs(l.ramp - ramp) / ramp);
  }
  EXPECT_LT(decay_error, 4.0 * std::numeric_limits<double>::epsilon());
  EXPECT_LT(ramp_error, 4.0 * std::numeric_limits<double>::epsilon());
}

TEST(LagStep, LimitsAndBadSteps) {
  EXPECT_EQ(lagStep(0.0).decay, 1.0);
  EXPECT_EQ(lagStep(0.0).ramp, 1.0);
  // Continuous across the series' end, to round-off.
  const double below = std::nextafter(0.5, 0.0);
  EXPECT_NEAR(lagStep(below).decay, lagStep(0.5).decay, 1e-15);
  EXPECT_NEAR(lagStep(below).ramp, lagStep(0.5).ramp, 1e-15);
  // Far past the underflow: no decay, the ramp weight 1 / z.
  EXPECT_EQ(lagStep(1e6).decay, 0.0);
  EXPECT_DOUBLE_EQ(lagStep(1e6).ramp, 1e-6);
  for (const double bad : {-1e-3, std::nan("")}) {
    EXPECT_TRUE(std::isnan(lagStep(bad).decay)) << bad;
    EXPECT_TRUE(std::isnan(lagStep(bad).ramp)) << bad;
  }
}

}  // namespace
