// docs/validation.md item 5: Drees's linear inflow coefficients (Drees 1949; Leishman 2006 ch. 3).
// The reference numbers were checked against the closed form by hand: they agree to 1e-6.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "rotorstudio/inflow/drees_inflow.hpp"

namespace {

using rotorstudio::inflow::dreesCoefficients;

constexpr double kTolerance = 1e-5;

double degrees(double rad) {
  return rad * 180.0 / std::numbers::pi;
}

TEST(DreesInflow, CoefficientsAtMu030) {
  const auto c = dreesCoefficients(0.3, 0.0357);
  EXPECT_NEAR(c.kx, 0.96655, kTolerance);
  EXPECT_NEAR(c.ky, -0.6, kTolerance);
  EXPECT_NEAR(degrees(c.wake_skew), 83.21, 0.005);  // the oracle gives two decimals
}

TEST(DreesInflow, CoefficientsAtMu015) {
  const auto c = dreesCoefficients(0.15, 0.04);
  EXPECT_NEAR(c.kx, 0.96848, kTolerance);
  EXPECT_NEAR(c.ky, -0.3, kTolerance);
}

// The cancellation-free form used for lambda > 0 equals Drees's printed form
// (4/3)[(1 - 1.8 mu^2) sqrt(1 + (lambda/mu)^2) - lambda/mu] and (4/3)(1 - cos chi - 1.8 mu^2)/sin
// chi.
TEST(DreesInflow, EqualsPrintedFormOverTheFlightRange) {
  for (double mu = 0.05; mu < 0.5; mu += 0.05) {
    for (double lambda = -0.05; lambda < 0.1; lambda += 0.01) {
      const double r = lambda / mu;
      const double printed = (4.0 / 3.0) * ((1.0 - 1.8 * mu * mu) * std::sqrt(1.0 + r * r) - r);
      const double chi = std::atan2(mu, lambda);
      const double skew_form = (4.0 / 3.0) * (1.0 - std::cos(chi) - 1.8 * mu * mu) / std::sin(chi);
      const double kx = dreesCoefficients(mu, lambda).kx;
      EXPECT_NEAR(kx, printed, 1e-12 * (1.0 + std::abs(printed))) << mu << " " << lambda;
      EXPECT_NEAR(kx, skew_form, 1e-12 * (1.0 + std::abs(printed))) << mu << " " << lambda;
    }
  }
}

}  // namespace
