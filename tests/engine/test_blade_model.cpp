// BladeModel: the structure of its tangents (symmetric M and K, skew-symmetric Coriolis matrix
// at rest), the analytic tangents against finite differences of the nonlinear force vector at a
// deformed, moving state, and element-count convergence of the frequencies.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <tuple>

#include "rotorstudio/input_error.hpp"
#include "rotorstudio/structure/blade_model.hpp"
#include "rotorstudio/structure/modes.hpp"
#include "support/test_rotors.hpp"

using namespace rotorstudio;
using structure::BladeKinematics;
using structure::BladeModel;

namespace {

// A rotor with every coupling switched on: precone, pretwist, offsets, non-uniform properties.
model::RotorSpec coupledRotor() {
  auto r = test::baselineRotor();
  r.analysis.elements = 4;
  r.sections[0].cg_offset = 0.02;
  r.sections[1].cg_offset = 0.01;
  r.sections[0].tension_offset = 0.01;
  r.sections[0].km1 = 0.01;
  r.sections[1].EIy *= 0.7;
  r.sections[1].mass *= 1.3;
  return r;
}

// A deterministic, smooth "random" state of moderate size.
Eigen::VectorXd pattern(Eigen::Index n, double scale, double phase) {
  Eigen::VectorXd v(n);
  for (Eigen::Index i = 0; i < n; ++i)
    v(i) = scale * std::sin(1.7 * static_cast<double>(i) + phase);
  return v;
}

double relativeError(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).norm() / std::max(b.norm(), 1e-300);
}

}  // namespace

TEST(BladeModel, DofCountFollowsMeshAndRoot) {
  const auto rotor = test::baselineRotor();
  // 6 DOFs per node, 3 inside each element, 6 clamped at a cantilever root.
  EXPECT_EQ(BladeModel(rotor, 10).dofCount(), 6 * 11 + 3 * 10 - 6);
  auto hinged = rotor;
  hinged.root.type = model::RootType::FlapLagHinge;
  hinged.root.torsion_spring = 5.0;
  EXPECT_EQ(BladeModel(hinged, 10).dofCount(), 6 * 11 + 3 * 10 - 3);
  EXPECT_THROW(BladeModel(rotor, 0), InputError);
}

TEST(BladeModel, LinearisedMatricesAtRestAreSymmetricAndCoriolisIsSkew) {
  const auto rotor = coupledRotor();
  const BladeModel blade(rotor);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(blade.dofCount());
  const auto f = blade.evaluate(zero, zero, zero, BladeKinematics{}, true);
  EXPECT_LT(relativeError(f.mass, f.mass.transpose()), 1e-13);
  EXPECT_LT(relativeError(f.stiffness, f.stiffness.transpose()), 1e-13);
  EXPECT_LT(relativeError(f.gyroscopic, -f.gyroscopic.transpose()), 1e-13);
  EXPECT_GT(f.gyroscopic.norm(), 1e-3);  // Coriolis coupling is present
  // The mass matrix is positive definite.
  Eigen::LLT<Eigen::MatrixXd> llt(0.5 * (f.mass + f.mass.transpose()));
  EXPECT_EQ(llt.info(), Eigen::Success);
}

TEST(BladeModel, StiffnessAtStaticEquilibriumIsSymmetric) {
  const BladeModel blade(coupledRotor());
  const Eigen::VectorXd q0 = blade.staticEquilibrium(BladeKinematics{});
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(blade.dofCount());
  const auto f = blade.evaluate(q0, zero, zero, BladeKinematics{}, true);
  EXPECT_LT(f.force.norm(), 1e-10);
  EXPECT_LT(relativeError(f.stiffness, f.stiffness.transpose()), 1e-12);
  EXPECT_LT(relativeError(f.mass, f.mass.transpose()), 1e-12);
}

// The analytic tangents (forward-mode AD; the translations' inertial terms and the mass in
// closed form) against central differences of S(q, q', q'') at a deformed, moving, pitching
// state: K = dS/dq, C = dS/dq', M = dS/dq'', with and without the sections' rotary inertia in
// bending, and for a blade whose stiffnesses are scaled by 1e-6, so that the inertial part of K
// is not hidden under the elastic one. S is affine in q'', so the differences of M are exact but
// for rounding.
class BladeTangents : public ::testing::TestWithParam<std::tuple<bool, double>> {};

TEST_P(BladeTangents, MatchFiniteDifferences) {
  auto rotor = coupledRotor();
  const auto [rotary_inertia, stiffness_scale] = GetParam();
  rotor.analysis.rotary_inertia = rotary_inertia;
  rotor.sections[1].km1 = 0.015;
  for (auto& section : rotor.sections) {
    section.EA *= stiffness_scale;
    section.EIy *= stiffness_scale;
    section.EIz *= stiffness_scale;
    section.GJ *= stiffness_scale;
  }
  const BladeModel blade(rotor);
  const Eigen::Index n = blade.dofCount();
  const Eigen::VectorXd q = pattern(n, 0.02, 0.3), qd = pattern(n, 0.05, 1.1),
                        qdd = pattern(n, 0.1, 2.0);
  BladeKinematics kin;
  kin.pitch = 0.12;
  kin.pitch_rate = -0.03;
  kin.pitch_accel = 0.02;
  const auto f = blade.evaluate(q, qd, qdd, kin, true);
  const double h = 1e-6, kMassStep = 0.1;
  Eigen::MatrixXd K(n, n), C(n, n), M(n, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    Eigen::VectorXd e = Eigen::VectorXd::Zero(n);
    e(j) = h;
    K.col(j) = (blade.evaluate(q + e, qd, qdd, kin, false).force -
                blade.evaluate(q - e, qd, qdd, kin, false).force) /
               (2 * h);
    C.col(j) = (blade.evaluate(q, qd + e, qdd, kin, false).force -
                blade.evaluate(q, qd - e, qdd, kin, false).force) /
               (2 * h);
    // Affine in q'': a large step has no truncation error and keeps the rounding small.
    const Eigen::VectorXd big = e * (kMassStep / h);
    M.col(j) = (blade.evaluate(q, qd, qdd + big, kin, false).force -
                blade.evaluate(q, qd, qdd - big, kin, false).force) /
               (2 * kMassStep);
  }
  EXPECT_LT(relativeError(f.stiffness, K), 1e-6);
  EXPECT_LT(relativeError(f.gyroscopic, C), 1e-6);
  EXPECT_LT(relativeError(f.mass, M), 1e-9);
  // The forces of the tangent and plain evaluations agree to round-off.
  EXPECT_LT((f.force - blade.evaluate(q, qd, qdd, kin, false).force).norm(),
            1e-12 * f.force.norm());
}

INSTANTIATE_TEST_SUITE_P(BladeModel, BladeTangents,
                         ::testing::Combine(::testing::Bool(), ::testing::Values(1.0, 1e-6)));

// A rigid, massless pitch motion enters the inertial forces: nonzero pitch acceleration loads
// the torsion DOFs even with the blade at rest.
TEST(BladeModel, PitchAccelerationLoadsTorsion) {
  const BladeModel blade(test::baselineRotor());
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(blade.dofCount());
  BladeKinematics kin;
  const auto rest = blade.evaluate(zero, zero, zero, kin, false).force;
  kin.pitch_accel = 1.0;
  const auto pitched = blade.evaluate(zero, zero, zero, kin, false).force;
  double torsion_change = 0.0, other_change = 0.0;
  for (Eigen::Index i = 0; i < blade.dofCount(); ++i) {
    const double d = std::abs(pitched(i) - rest(i));
    (blade.dofKind(i) == structure::DofKind::Torsion ? torsion_change : other_change) += d;
  }
  EXPECT_GT(torsion_change, 1e-5);
  EXPECT_LT(other_change, 1e-12);
}

// Under rotation alone, the blade stretches by the centrifugal force: for a uniform blade with
// EA, u(1) = (1/EA) int_0^1 T dx with T(x) = (1 - x^2)/2, i.e. 1/(3 EA), to first order.
TEST(BladeModel, CentrifugalStretchMatchesClosedForm) {
  auto rotor = test::uniformBlade(0.01, 0.03, 0.006, 400.0, 0.035, 6);
  const BladeModel blade(rotor);
  const Eigen::VectorXd q0 = blade.staticEquilibrium(BladeKinematics{});
  const double tip = blade.displacementAt(q0, 1.0).u;
  EXPECT_NEAR(tip, 1.0 / (3.0 * 400.0), 2e-3 / (3.0 * 400.0));
  EXPECT_NEAR(blade.displacementAt(q0, 1.0).w, 0.0, 1e-14);
}

// Frequencies converge monotonically from above as elements are added (a conforming
// displacement method), and 10 elements are within 0.05 % of 40 for the first six modes.
TEST(BladeModel, FrequenciesConvergeWithElementCount) {
  auto rotor = test::baselineRotor();
  const auto reference = structure::computeModes(BladeModel(rotor, 40), 6);
  double previous_error = 1e9;
  for (const int elements : {3, 5, 10, 20}) {
    const auto basis = structure::computeModes(BladeModel(rotor, elements), 6);
    double error = 0.0;
    for (std::size_t i = 0; i < 6; ++i) {
      const double f = basis.modes[i].frequency, r = reference.modes[i].frequency;
      EXPECT_GE(f, r * (1.0 - 1e-9)) << elements << " elements, mode " << i;
      error = std::max(error, std::abs(f / r - 1.0));
    }
    EXPECT_LT(error, previous_error) << elements << " elements";
    previous_error = error;
    if (elements == 10) {
      EXPECT_LT(error, 5e-4);
    }
  }
}

TEST(Modes, AreMassNormalisedAndClassified) {
  const BladeModel blade(test::baselineRotor());
  const auto basis = structure::computeModes(blade, 8);
  ASSERT_EQ(basis.modes.size(), 8u);
  for (std::size_t i = 0; i < basis.modes.size(); ++i) {
    const auto& m = basis.modes[i];
    EXPECT_NEAR(m.shape.dot(basis.mass * m.shape), 1.0, 1e-10);
    double sum = 0.0;
    for (double s : m.energy_share)
      sum += s;
    EXPECT_NEAR(sum, 1.0, 1e-12);
    if (i > 0) {
      EXPECT_GE(m.frequency, basis.modes[i - 1].frequency);
    }
  }
  // BO-105-like ordering: lag, flap, flap, torsion.
  EXPECT_EQ(basis.modes[0].kind, structure::ModeKind::Lag);
  EXPECT_EQ(basis.modes[1].kind, structure::ModeKind::Flap);
  EXPECT_EQ(basis.modes[3].kind, structure::ModeKind::Torsion);
}

TEST(Modes, FanSweepStartsNearNonRotatingAndRisesWithSpeed) {
  const BladeModel blade(test::baselineRotor());
  const auto fan = structure::fanSweep(blade, 4, 0.2, 1.2, 0.2);
  ASSERT_EQ(fan.size(), 6u);
  EXPECT_NEAR(fan.back().omega_ratio, 1.2, 1e-12);
  for (std::size_t i = 1; i < fan.size(); ++i) {
    // Centrifugal stiffening: the first flap frequency (in nominal-Omega units) rises.
    EXPECT_GT(fan[i].frequencies[1], fan[i - 1].frequencies[1]);
  }
  EXPECT_THROW(structure::fanSweep(blade, 4, 0.0, 1.0, 0.0), std::invalid_argument);
}

// The axial-only force path equals the axial rows of the full force vector at rest.
TEST(BladeModel, AxialForceMatchesTheFullForceVector) {
  const BladeModel blade(coupledRotor());
  const Eigen::Index n = blade.dofCount();
  const Eigen::VectorXd q = pattern(n, 0.02, 0.7), zero = Eigen::VectorXd::Zero(n);
  BladeKinematics kin;
  kin.pitch = 0.2;
  const Eigen::VectorXd full = blade.evaluate(q, zero, zero, kin, false).force;
  const Eigen::VectorXd axial = blade.axialForce(q, kin);
  Eigen::Index k = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (blade.dofKind(i) != structure::DofKind::Axial)
      continue;
    EXPECT_NEAR(axial(k), full(i), 1e-12 * full.norm()) << i;
    ++k;
  }
  EXPECT_EQ(k, axial.size());
}

// The axial force along a trajectory q(psi) = q + psi q' + psi^2/2 q'' with the pitch moving
// too: the jets' rates equal central differences of axialForce in psi.
TEST(BladeModel, AxialForceRatesMatchDifferencesAlongTheTrajectory) {
  const BladeModel blade(coupledRotor());
  const Eigen::Index n = blade.dofCount();
  const Eigen::VectorXd q = pattern(n, 0.02, 0.7), qd = pattern(n, 0.03, 1.9),
                        qdd = pattern(n, 0.05, 0.3);
  BladeKinematics kin;
  kin.pitch = 0.2;
  kin.pitch_rate = 0.05;
  kin.pitch_accel = -0.2;
  const auto at = [&](double t) {
    BladeKinematics k = kin;
    k.pitch = kin.pitch + t * kin.pitch_rate + 0.5 * t * t * kin.pitch_accel;
    return blade.axialForce(q + t * qd + 0.5 * t * t * qdd, k);
  };
  const double h = 1e-4;
  const Eigen::VectorXd rate = (at(h) - at(-h)) / (2 * h);
  const Eigen::VectorXd second = (at(h) - 2 * at(0.0) + at(-h)) / (h * h);
  const structure::AxialForceRates jets = blade.axialForceRates(q, qd, qdd, kin);
  EXPECT_LT(relativeError(jets.value, at(0.0)), 1e-14);
  EXPECT_LT(relativeError(jets.rate, rate), 1e-7);
  EXPECT_LT(relativeError(jets.second_rate, second), 1e-5);
  EXPECT_GT(jets.second_rate.norm(), 1e-3 * jets.rate.norm());  // not a comparison of zeros
}

// The reduced axial force (precomputed quadratic in the basis coordinates, the offset terms at
// their Gauss points) equals the Gauss-point loop of axialForceRates on q0 + B p, with the
// tension and centre-of-mass offsets of coupledRotor, a moving pitch and a rotor speed off 1.
TEST(BladeModel, ReducedAxialForceMatchesTheFullOne) {
  for (const bool offsets : {true, false}) {
    auto rotor = coupledRotor();
    if (!offsets) {
      for (auto& s : rotor.sections)
        s.cg_offset = s.tension_offset = 0.0;
    }
    const BladeModel blade(rotor);
    const Eigen::Index n = blade.dofCount(), m = 5;
    Eigen::MatrixXd basis(n, m);
    for (Eigen::Index k = 0; k < m; ++k)
      basis.col(k) = pattern(n, 0.03, 0.4 + static_cast<double>(k));
    const Eigen::VectorXd q0 = pattern(n, 0.01, 2.3);
    const structure::ReducedAxialForce reduced = blade.reducedAxialForce(q0, basis);
    Eigen::VectorXd p(m), pd(m), pdd(m);
    p << 0.3, -0.2, 0.5, 0.1, -0.4;
    pd << -0.1, 0.4, 0.2, -0.3, 0.6;
    pdd << 0.5, 0.1, -0.6, 0.2, 0.3;
    BladeKinematics kin;
    kin.omega_ratio = 1.07;
    kin.pitch = 0.2;
    kin.pitch_rate = 0.05;
    kin.pitch_accel = -0.2;
    const structure::AxialForceRates full =
        blade.axialForceRates(q0 + basis * p, basis * pd, basis * pdd, kin);
    const structure::AxialForceRates fast = reduced.rates(p, pd, pdd, kin);
    EXPECT_LT(relativeError(fast.value, full.value), 1e-12) << offsets;
    EXPECT_LT(relativeError(fast.rate, full.rate), 1e-12) << offsets;
    EXPECT_LT(relativeError(fast.second_rate, full.second_rate), 1e-12) << offsets;
    EXPECT_GT(full.second_rate.norm(), 1e-3 * full.value.norm());  // not a comparison of zeros
  }
  const BladeModel blade(coupledRotor());
  EXPECT_THROW(blade.reducedAxialForce(Eigen::VectorXd::Zero(3), Eigen::MatrixXd::Zero(3, 2)),
               std::invalid_argument);
}

// A negative (divergent) or non-finite frequency is not a result to show;
// zero up to round-off is a rigid-body mode.
TEST(RequirePhysical, RefusesNegativeAndNonFiniteFrequencies) {
  EXPECT_NO_THROW(structure::requirePhysical({0.0, -1e-9, 1.12, 3.4}, 1.0));
  try {
    structure::requirePhysical({0.7, -2.7e145, 3.4}, 1.0);
    ADD_FAILURE() << "a negative frequency was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("mode 2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(structure::requirePhysical({0.7, std::nan("")}, 0.5), std::runtime_error);
  EXPECT_THROW(structure::requirePhysical({HUGE_VAL}, 0.5), std::runtime_error);
}
