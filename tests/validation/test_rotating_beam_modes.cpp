// docs/validation.md items 1-4: rotating-beam frequencies against published tables and closed
// forms.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "rotorstudio/structure/modes.hpp"
#include "support/test_rotors.hpp"

using namespace rotorstudio;
using structure::ModeKind;

namespace {

// Frequencies of the given kind, ascending.
std::vector<double> frequenciesOf(const structure::ModalBasis& basis, ModeKind kind) {
  std::vector<double> out;
  for (const auto& m : basis.modes) {
    if (m.kind == kind)
      out.push_back(m.frequency);
  }
  return out;
}

struct WrightRow {
  double eta;
  double flap[3];
};

// Wright et al. 1982 / Hodges & Rutkowski 1981: omega / sqrt(EI / (m L^4)) of a uniform
// rotating cantilever, zero hub offset (docs/validation.md item 1).
constexpr WrightRow kWright[] = {{4.0, {5.5850, 24.2733, 63.9668}},
                                 {8.0, {9.2568, 29.9954, 70.2930}},
                                 {12.0, {13.1702, 37.6031, 79.6145}}};

}  // namespace

class RotatingCantilever : public ::testing::TestWithParam<WrightRow> {};

// In model units a blade with EI = 1/eta^2 has omega/Omega = tabulated / eta. A very stiff
// axial and torsion direction makes it the inextensional Euler-Bernoulli beam of the table;
// the lag stiffness is the flap stiffness, so the lag branch obeys omega_lag^2 = omega^2 - 1.
TEST_P(RotatingCantilever, FlapAndLagMatchWrightTable) {
  const WrightRow row = GetParam();
  const double EI = 1.0 / (row.eta * row.eta);
  const auto rotor = test::uniformBlade(EI, EI * 1.0000001, 1.0, 1e6, 0.001, 12);
  const structure::BladeModel blade(rotor);
  const auto basis = structure::computeModes(blade, 12);
  const auto flap = frequenciesOf(basis, ModeKind::Flap);
  const auto lag = frequenciesOf(basis, ModeKind::Lag);
  ASSERT_GE(flap.size(), 3u);
  ASSERT_GE(lag.size(), 3u);
  const double tolerance[3] = {1e-3, 1e-3, 5e-3};
  for (std::size_t i = 0; i < 3; ++i) {
    const double expected = row.flap[i] / row.eta;
    EXPECT_NEAR(flap[i], expected, tolerance[i] * expected) << "flap " << i + 1;
    const double expected_lag = std::sqrt(expected * expected - 1.0);
    EXPECT_NEAR(lag[i], expected_lag, tolerance[i] * expected_lag) << "lag " << i + 1;
  }
}

INSTANTIATE_TEST_SUITE_P(WrightTable, RotatingCantilever, ::testing::ValuesIn(kWright));

// Non-rotating row of the table (eta = 0): omega / sqrt(EI/(m L^4)) with Omega -> 0, taken as
// EI = 1 and a rotor speed of 1e-4 of nominal.
TEST(RotatingCantilever, NonRotatingRowMatchesEulerBernoulli) {
  const auto rotor = test::uniformBlade(1.0, 1.0000001, 1.0, 1e6, 0.001, 12);
  const structure::BladeModel blade(rotor);
  const auto basis = structure::computeModes(blade, 8, 1e-4);
  const auto flap = frequenciesOf(basis, ModeKind::Flap);
  ASSERT_GE(flap.size(), 3u);
  const double expected[3] = {3.5160, 22.0345, 61.6972};
  const double tolerance[3] = {1e-3, 1e-3, 5e-3};
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(flap[i], expected[i], tolerance[i] * expected[i]) << "flap " << i + 1;
  }
}

// docs/validation.md item 2: uniform torsion with k_m1 = 0,
// omega/Omega = sqrt(((2n - 1) pi / 2)^2 GJ / k_m^2 + 1).
TEST(UniformTorsion, FrequenciesIncludeThePropellerMoment) {
  for (const double GJ : {0.00615, 0.02}) {
    const double km = 0.035;
    const auto rotor = test::uniformBlade(0.0108, 0.0268, GJ, 400.0, km, 10);
    const structure::BladeModel blade(rotor);
    const auto torsion = frequenciesOf(structure::computeModes(blade, 20), ModeKind::Torsion);
    ASSERT_GE(torsion.size(), 2u);
    for (std::size_t n = 1; n <= 2; ++n) {
      const double k = (2.0 * static_cast<double>(n) - 1.0) * std::numbers::pi / 2.0;
      const double expected = std::sqrt(k * k * GJ / (km * km) + 1.0);
      EXPECT_NEAR(torsion[n - 1], expected, 5e-3 * expected) << "GJ " << GJ << " mode " << n;
    }
  }
}

// docs/validation.md item 3: the baseline rotor as a uniform, untwisted blade. The published values
// are those of the inextensional Euler-Bernoulli beam, so EA is made very large here; the
// baseline's own EA = 400 stretches the blade by 0.08 % and raises the first lag frequency by
// 0.11 % (BaselineRotor.ExtensibilityRaisesLagSlightly).
TEST(BaselineRotor, UniformBladeFrequencies) {
  auto rotor = test::baselineRotor();
  rotor.pretwist = 0.0;
  rotor.precone = 0.0;
  for (auto& s : rotor.sections)
    s.EA = 1e6;
  const structure::BladeModel blade(rotor);
  const auto basis = structure::computeModes(blade, 10);
  const auto flap = frequenciesOf(basis, ModeKind::Flap);
  const auto lag = frequenciesOf(basis, ModeKind::Lag);
  const auto torsion = frequenciesOf(basis, ModeKind::Torsion);
  ASSERT_GE(flap.size(), 3u);
  ASSERT_GE(lag.size(), 2u);
  ASSERT_GE(torsion.size(), 1u);
  EXPECT_NEAR(flap[0], 1.126, 1e-3 * 1.126);
  EXPECT_NEAR(flap[1], 3.422, 1e-3 * 3.422);
  EXPECT_NEAR(flap[2], 7.667, 5e-3 * 7.667);
  EXPECT_NEAR(lag[0], 0.701, 1e-3 * 0.701);
  EXPECT_NEAR(lag[1], 4.300, 1e-3 * 4.300);
  EXPECT_NEAR(torsion[0], 3.66, 5e-3 * 3.66);
}

TEST(BaselineRotor, ExtensibilityRaisesLagSlightly) {
  auto stiff = test::baselineRotor();
  stiff.pretwist = stiff.precone = 0.0;
  auto soft = stiff;
  for (auto& s : stiff.sections)
    s.EA = 1e6;
  const auto a = structure::computeModes(structure::BladeModel(stiff), 1);
  const auto b = structure::computeModes(structure::BladeModel(soft), 1);
  ASSERT_EQ(b.modes[0].kind, ModeKind::Lag);
  const double rise = b.modes[0].frequency / a.modes[0].frequency - 1.0;
  EXPECT_GT(rise, 0.0005);
  EXPECT_LT(rise, 0.003);
}

// docs/validation.md item 3: pretwist couples flap and lag only through EIz - EIy; with EIy = EIz
// the twisted blade's bending frequencies equal the untwisted blade's.
TEST(BaselineRotor, PretwistShiftVanishesForEqualBendingStiffness) {
  auto twisted = test::baselineRotor();
  twisted.precone = 0.0;
  for (auto& s : twisted.sections)
    s.EIz = s.EIy;
  auto straight = twisted;
  straight.pretwist = 0.0;
  const auto a = structure::computeModes(structure::BladeModel(twisted), 6);
  const auto b = structure::computeModes(structure::BladeModel(straight), 6);
  for (std::size_t i = 0; i < a.modes.size(); ++i) {
    if (a.modes[i].kind == ModeKind::Torsion)
      continue;  // the propeller moment sees cos 2 theta
    EXPECT_NEAR(a.modes[i].frequency, b.modes[i].frequency, 1e-9 * b.modes[i].frequency) << i;
  }
  // ...whereas with the baseline's EIz != EIy the twist does shift the bending frequencies.
  auto coupled = test::baselineRotor();
  coupled.precone = 0.0;
  auto uncoupled = coupled;
  uncoupled.pretwist = 0.0;
  const auto c = structure::computeModes(structure::BladeModel(coupled), 3);
  const auto d = structure::computeModes(structure::BladeModel(uncoupled), 3);
  double shift = 0.0;
  for (std::size_t i = 0; i < c.modes.size(); ++i) {
    shift += std::abs(c.modes[i].frequency - d.modes[i].frequency);
  }
  EXPECT_GT(shift, 1e-4);
}

// docs/validation.md item 4: a blade hinged at e = 0 flaps at exactly 1/rev, elastic or not (rigid
// rotation about the hinge bends nothing, and the FE space holds it exactly). In the
// moderate-deflection strain the centrifugal stretch (N/EA) perturbs this at second order, so
// the baseline's flexible blade is taken with a large EA.
TEST(ArticulatedRoot, HingeAtCentreFlapsAtExactlyOnePerRev) {
  auto rotor = test::baselineRotor();
  rotor.precone = 0.0;
  rotor.pretwist = 0.0;
  rotor.root.type = model::RootType::FlapHinge;
  for (auto& s : rotor.sections)
    s.EA = 1e7;
  const auto flap =
      frequenciesOf(structure::computeModes(structure::BladeModel(rotor), 3), ModeKind::Flap);
  ASSERT_FALSE(flap.empty());
  EXPECT_NEAR(flap[0], 1.0, 1e-6);
}

// docs/validation.md item 4: a rigid blade hinged at e has omega^2 = 1 + (3/2) e / (1 - e). The
// blade is made stiff (EI = 1e3: the elastic effect is below 1e-6) but not so stiff that round-off
// in the eigenproblem matters.
TEST(ArticulatedRoot, RigidBladeFlapFrequencyFromHingeOffset) {
  for (const double e : {0.0, 0.05, 0.1}) {
    auto rotor = test::uniformBlade(1e3, 1e3, 10.0, 1e7, 0.01, 2);
    rotor.root.type = model::RootType::FlapHinge;
    rotor.root.offset = e;
    rotor.root_cutout = std::max(rotor.root_cutout, e);
    const auto basis = structure::computeModes(structure::BladeModel(rotor), 1);
    const double expected = std::sqrt(1.0 + 1.5 * e / (1.0 - e));
    EXPECT_NEAR(basis.modes[0].frequency, expected, 1e-6 * expected) << "e = " << e;
    EXPECT_EQ(basis.modes[0].kind, ModeKind::Flap);
  }
}

// A flap spring across the hinge adds k / I_b to omega^2 for the rigid blade at e = 0
// (I_b = 1/3 in model units); the blade's own bending under the spring moment is O(k / EI).
TEST(ArticulatedRoot, FlapSpringRaisesTheRigidFrequency) {
  auto rotor = test::uniformBlade(1e5, 1e5, 10.0, 1e7, 0.01, 2);
  rotor.root.type = model::RootType::FlapHinge;
  rotor.root.flap_spring = 0.1;
  const auto basis = structure::computeModes(structure::BladeModel(rotor), 1);
  EXPECT_NEAR(basis.modes[0].frequency, std::sqrt(1.0 + 0.1 * 3.0), 1e-6);
}

// Rigid lag hinge at offset e: omega^2 = (3/2) e / (1 - e) (Johnson, Helicopter Theory, 9.3).
TEST(ArticulatedRoot, RigidBladeLagFrequencyFromHingeOffset) {
  const double e = 0.08;
  auto rotor = test::uniformBlade(1e3, 1e3, 10.0, 1e7, 0.01, 2);
  rotor.root.type = model::RootType::FlapLagHinge;
  rotor.root.offset = e;
  const auto basis = structure::computeModes(structure::BladeModel(rotor), 2);
  const auto lag = frequenciesOf(basis, ModeKind::Lag);
  ASSERT_FALSE(lag.empty());
  EXPECT_NEAR(lag[0], std::sqrt(1.5 * e / (1.0 - e)), 1e-6);
}
