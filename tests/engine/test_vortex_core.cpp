// Vatistas core and viscous core growth (docs/validation.md item 11; vortex_core.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "rotorstudio/inflow/biot_savart.hpp"
#include "rotorstudio/inflow/vortex_core.hpp"

namespace {

namespace inflow = rotorstudio::inflow;
using std::numbers::pi;

TEST(VortexCore, VatistasAtTheCoreRadiusItem11) {
  for (const double rc : {1e-3, 0.0055, 0.3, 2.0}) {
    // n = 2: 2^(-1/2) of the potential swirl; n = 1: 1/2.
    EXPECT_NEAR(inflow::vatistasFactor(rc, rc, 2.0), 1.0 / std::sqrt(2.0), 1e-15);
    EXPECT_NEAR(inflow::vatistasFactor(rc, rc, 1.0), 0.5, 1e-15);
    const double potential = 1.0 / (2.0 * pi * rc);
    EXPECT_NEAR(inflow::vatistasSwirl(1.0, rc, rc, 2.0) / potential, 1.0 / std::sqrt(2.0), 1e-14);
    EXPECT_NEAR(inflow::vatistasSwirl(1.0, rc, rc, 1.0) / potential, 0.5, 1e-14);
  }
}

TEST(VortexCore, VatistasMatchesItsDefinitionAndLimits) {
  const double rc = 0.05;
  for (const double n : {1.0, 2.0, 3.5}) {
    for (const double h : {1e-4, 0.01, 0.05, 0.2, 3.0}) {
      const double direct = h * h / std::pow(std::pow(rc, 2.0 * n) + std::pow(h, 2.0 * n), 1.0 / n);
      EXPECT_NEAR(inflow::vatistasFactor(h, rc, n), direct, 1e-14) << n << " " << h;
    }
  }
  // Solid-body rotation inside the core: V ~ Gamma h / (2 pi rc^2) as h -> 0.
  EXPECT_NEAR(inflow::vatistasSwirl(1.0, 1e-6, rc, 2.0), 1e-6 / (2.0 * pi * rc * rc), 1e-12);
  EXPECT_EQ(inflow::vatistasSwirl(1.0, 0.0, rc, 2.0), 0.0);
  EXPECT_EQ(inflow::vatistasFactor(0.3, 0.0, 2.0), 1.0);  // potential vortex
  EXPECT_EQ(inflow::vatistasFactor(0.0, 0.0, 2.0), 0.0);
  // Large n tends to the Rankine core without overflow.
  EXPECT_NEAR(inflow::vatistasFactor(0.5 * rc, rc, 400.0), 0.25, 1e-3);
  EXPECT_NEAR(inflow::vatistasFactor(2.0 * rc, rc, 400.0), 1.0, 1e-3);
}

TEST(VortexCore, CoreGrowthLaw) {
  const double rc0 = 0.0055, delta = 100.0, nu = 1.49e-8;
  EXPECT_EQ(inflow::coreRadius(rc0, delta, nu, 0.0), rc0);
  EXPECT_EQ(inflow::coreRadius(rc0, delta, nu, -1.0), rc0);
  for (const double zeta : {0.5, 2.0 * pi, 6.0 * pi}) {
    const double rc = inflow::coreRadius(rc0, delta, nu, zeta);
    EXPECT_NEAR(rc * rc - rc0 * rc0, 4.0 * 1.25643 * delta * nu * zeta, 1e-18);
  }
  // Nondimensional viscosity of the baseline rotor (R = 4.94 m, Omega = 40.1 rad/s).
  EXPECT_NEAR(inflow::modelViscosity(1.461e-5, 40.1, 4.94), 1.461e-5 / (40.1 * 4.94 * 4.94), 1e-22);
  // 1 + 2 alpha = exp(alpha) defines Oseen's constant.
  EXPECT_NEAR(1.0 + 2.0 * inflow::kOseenAlpha, std::exp(inflow::kOseenAlpha), 1e-4);
}

TEST(VortexCore, SegmentVelocityCarriesTheVatistasFactor) {
  // A long straight segment looks like an infinite line vortex near its middle: the Biot-Savart
  // segment with a core reproduces the Vatistas n = 2 swirl.
  const double rc = 0.02;
  inflow::VortexSegment segment{{0.0, 0.0, -1e4}, {0.0, 0.0, 1e4}, 1.0, rc};
  for (const double h : {0.2 * rc, rc, 3.0 * rc}) {
    const Eigen::Vector3d v = inflow::segmentVelocity(segment, {h, 0.0, 0.0});
    EXPECT_NEAR(v.y(), inflow::vatistasSwirl(1.0, h, rc, 2.0), 1e-8 * std::abs(v.y()));
    EXPECT_EQ(v.x(), 0.0);
    EXPECT_EQ(v.z(), 0.0);
  }
}

}  // namespace
