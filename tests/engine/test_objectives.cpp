#include <gtest/gtest.h>

#include <cmath>

#include "rotorstudio/loads/vibratory_loads.hpp"
#include "rotorstudio/optim/objectives.hpp"

using namespace rotorstudio;

TEST(Objectives, EuclideanNormSeparatesForcesAndMoments) {
  const loads::LoadVector f = {0.03, 0.04, 0.0, 0.0, 0.6, 0.8};
  EXPECT_NEAR(optim::euclideanObjective(f), 0.05 + 1.0, 1e-15);
  optim::EuclideanSettings s;
  s.force_weight = 2.0;
  s.utopia = {0.03, 0.04, 0.0, 0.0, 0.0, 0.0};
  EXPECT_NEAR(optim::euclideanObjective(f, s), 1.0, 1e-15);
}

TEST(Objectives, MinMaxIsTheWorstRatioToBaseline) {
  const loads::LoadVector base = {1, 1, 1, 1, 1, 2};
  EXPECT_DOUBLE_EQ(optim::minMaxObjective({0.8, 0.9, 0.7, 0.5, 0.85, 1.0}, base), 0.9);
  EXPECT_DOUBLE_EQ(optim::minMaxObjective(base, base), 1.0);
  EXPECT_THROW(optim::minMaxObjective(base, {1, 1, 0, 1, 1, 1}), std::invalid_argument);
  EXPECT_DOUBLE_EQ(optim::weightedObjective(base, base, {1, 1, 1, 1, 1, 1}), 6.0);
}

TEST(VibratoryLoads, NormalisesForcesByThrustAndMomentsByTorque) {
  std::vector<loads::LoadVector> fixed(72);
  for (std::size_t i = 0; i < fixed.size(); ++i) {
    const double psi = 2.0 * M_PI * static_cast<double>(i) / 72.0;
    fixed[i] = {0.1 * std::cos(4 * psi),        0.0, 10.0 + 0.5 * std::sin(4 * psi), 0.0,
                0.02 * std::cos(4 * psi + 1.0), -2.0};
  }
  const auto v = loads::vibratoryLoads(fixed, 4);
  EXPECT_NEAR(v.thrust, 10.0, 1e-12);
  EXPECT_NEAR(v.torque, 2.0, 1e-12);
  EXPECT_NEAR(v.normalized[loads::kFx], 0.01, 1e-12);
  EXPECT_NEAR(v.normalized[loads::kFz], 0.05, 1e-12);
  EXPECT_NEAR(v.normalized[loads::kMy], 0.01, 1e-12);
  EXPECT_NEAR(v.harmonic[loads::kFz].sin, 0.5, 1e-12);
  fixed.assign(72, loads::LoadVector{});
  EXPECT_THROW(loads::vibratoryLoads(fixed, 4), std::runtime_error);
}
