// Every corner of the paper's design space (EIy, EIz, GJ +-30 %, mass +-20 % about the baseline)
// trims and gives finite vibratory loads with linear inflow and propulsive trim, with
// quasi-steady and with unsteady aerodynamics. 32 full evaluations: label `slow`, outside the
// sanitizer pass. (Before the indicial memory was linearised in the FET Jacobian, 8 of the 16
// corners did not converge with unsteady aerodynamics.)
#include <gtest/gtest.h>

#include <cmath>
#include <tuple>

#include "rotorstudio/aeroelastic/rotor_evaluation.hpp"
#include "rotorstudio/model/design_vector.hpp"
#include "support/test_rotors.hpp"

using namespace rotorstudio;

namespace {

// The design at corner `corner` (bit i: variable i at its upper bound) of the paper's bounds.
model::DesignVector cornerDesign(const model::RotorSpec& rotor, int corner) {
  const auto base = model::baselineDesign(rotor).asArray();
  const std::array<double, 4> spread = {0.3, 0.3, 0.3, 0.2};
  std::array<double, 4> x{};
  for (std::size_t i = 0; i < 4; ++i) {
    x[i] = base[i] * (1.0 + ((corner >> i) & 1 ? spread[i] : -spread[i]));
  }
  return model::DesignVector::fromArray(x);
}

}  // namespace

class DesignCorner : public ::testing::TestWithParam<std::tuple<int, model::Aerodynamics>> {};

TEST_P(DesignCorner, Trims) {
  auto rotor = test::baselineRotor();
  rotor.analysis.aerodynamics = std::get<1>(GetParam());
  const auto e = aeroelastic::evaluateRotor(
      model::applyDesign(rotor, cornerDesign(rotor, std::get<0>(GetParam())), "corner"));
  ASSERT_TRUE(e.converged) << e.failure;
  for (const double r : e.trim.residual)
    EXPECT_LT(std::abs(r), 1e-8);
  for (const double f : e.vibratory.normalized) {
    EXPECT_TRUE(std::isfinite(f));
    EXPECT_GT(f, 0.0);
  }
}

INSTANTIATE_TEST_SUITE_P(PaperBounds, DesignCorner,
                         ::testing::Combine(::testing::Range(0, 16),
                                            ::testing::Values(model::Aerodynamics::QuasiSteady,
                                                              model::Aerodynamics::Unsteady)));

// Case III's model at every corner: the free wake (every blade's own near wake included) and
// unsteady aerodynamics, from cold: at engine 0.4.0 all 16 converge, with induced power factors
// above Munk's minimum.
class FreeWakeDesignCorner : public ::testing::TestWithParam<int> {};

TEST_P(FreeWakeDesignCorner, TrimsWithTheWakeCoupled) {
  auto rotor = test::baselineRotor();
  rotor.analysis.inflow = model::InflowKind::FreeWake;
  const auto e = aeroelastic::evaluateRotor(
      model::applyDesign(rotor, cornerDesign(rotor, GetParam()), "corner"));
  ASSERT_TRUE(e.converged) << e.failure;
  EXPECT_LT(e.wake.inflow_change, 2e-3);
  EXPECT_GE(e.performance.induced_power_factor, 1.0);
  for (const double f : e.vibratory.normalized) {
    EXPECT_TRUE(std::isfinite(f));
    EXPECT_GT(f, 0.0);
  }
}

INSTANTIATE_TEST_SUITE_P(PaperBounds, FreeWakeDesignCorner, ::testing::Range(0, 16));
