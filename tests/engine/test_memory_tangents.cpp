// The unsteady memory's tangents (BladeResponseSystem::memoryLinearisation): the blocks coupling
// the residual at one trajectory point to the state at other points equal finite differences of
// the residual with the memory re-marched along the perturbed trajectory. The linearisation holds
// the separation point fixed, so the test airfoil separates late (alpha1 = 40 deg: f stays 1);
// What the linearisation also leaves out is the dependence of the step gains on the section speed
// (the semi-chords travelled per step, the Mach number). Flap and torsion perturbations act on
// the memory through the angle of attack; lag perturbations act mostly through the speed, so
// they are not checked here (their memory coupling is weak and approximate: Newton still
// converges, see the corner designs in tests/slow).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "rotorstudio/aeroelastic/blade_airloads.hpp"
#include "rotorstudio/aeroelastic/blade_response_system.hpp"
#include "rotorstudio/inflow/drees_inflow.hpp"
#include "rotorstudio/inflow/uniform_inflow.hpp"
#include "rotorstudio/response/fet_solver.hpp"
#include "support/blade_setup.hpp"
#include "support/test_rotors.hpp"

using namespace rotorstudio;

namespace {

// The baseline blade near its trim, with an airfoil that separates late (alpha1 = 40 deg).
model::RotorSpec lateSeparation() {
  auto rotor = test::baselineRotor();
  rotor.airfoil.alpha1 = 40.0 * std::numbers::pi / 180.0;
  return rotor;
}

struct UnsteadyBlade : test::BladeSetup<inflow::DreesInflow> {
  aeroelastic::OperatingPoint op{0.253, 0.018, -0.086, 0.095, -0.04};
  UnsteadyBlade() : BladeSetup(lateSeparation(), 0.0049, 0.3, 0.095) {}
  aeroelastic::BladeResponseSystem system() const {
    return BladeSetup::system(op, rotor.flight.advance_ratio);
  }
};

// A smooth periodic trajectory of moderate amplitude on the 16 x 7 FET quadrature azimuths.
std::vector<response::ModalPoint> trajectory(Eigen::Index n) {
  std::vector<response::ModalPoint> points;
  const int count = 16 * 7;
  for (int k = 0; k < count; ++k) {
    const double psi = 2.0 * std::numbers::pi * (k + 0.5) / count;
    response::ModalPoint p{psi, Eigen::VectorXd(n), Eigen::VectorXd(n), Eigen::VectorXd(n)};
    for (Eigen::Index i = 0; i < n; ++i) {
      const double a = 0.02 / static_cast<double>(i + 1), w = static_cast<double>(1 + i % 3);
      const double phase = 0.7 * static_cast<double>(i);
      p.p(i) = a * std::cos(w * psi + phase);
      p.pd(i) = -a * w * std::sin(w * psi + phase);
      p.pdd(i) = -a * w * w * std::cos(w * psi + phase);
    }
    points.push_back(p);
  }
  return points;
}

}  // namespace

TEST(MemoryTangents, MatchDifferencesOfTheRemarchedMemory) {
  const UnsteadyBlade setup;
  auto system = setup.system();
  const Eigen::Index n = system.size();
  const auto points = trajectory(n);
  system.beginIteration(points);
  const response::MemoryLinearisation memory = system.memoryLinearisation(points);
  ASSERT_EQ(memory.count(), points.size());
  memory.validate(n);

  // Perturb p (then p') of mode `mode` at point k only and re-march; the residual at a later
  // point i changes by the memory block. (At i = k the local tangent enters as well; it is checked
  // against differences in test_blade_model.cpp.)
  const std::size_t k = 40;
  for (const std::size_t i : {std::size_t{41}, std::size_t{44}, std::size_t{52}, std::size_t{70}}) {
    const Eigen::MatrixXd block = memory.block(i, k);
    for (Eigen::Index mode = 0; mode < n; ++mode) {
      if (setup.basis.modes[static_cast<std::size_t>(mode)].kind == structure::ModeKind::Lag)
        continue;
      for (const bool rate : {false, true}) {
        const double h = 1e-5;
        auto moved = points;
        (rate ? moved[k].pd : moved[k].p)(mode) += h;
        auto perturbed = setup.system();
        perturbed.beginIteration(moved);
        auto base = setup.system();
        base.beginIteration(points);
        Eigen::VectorXd total =
            (perturbed.residual(moved[i], false).r - base.residual(points[i], false).r) / h;
        const Eigen::VectorXd predicted = block.col(rate ? n + mode : mode);
        const double scale = std::max(total.norm(), 1e-12);
        EXPECT_GT(scale, 1e-8) << "i " << i << " mode " << mode;  // a coupling, not zeros
        EXPECT_LT((predicted - total).norm(), 0.006 * scale + 1e-9)
            << "i " << i << " mode " << mode << (rate ? " p'" : " p") << "\npredicted "
            << predicted.transpose() << "\ndifference " << total.transpose();
      }
    }
  }
}

// The memory itself is the trajectory's periodic memory, whatever point its march starts from: in
// hover without cyclic pitch the airloads do not depend on the azimuth itself, so a trajectory
// shifted by m points around the revolution has the memory, and so the residuals, of the original
// shifted by m points. The baseline airfoil: its separation point moves with the angle of attack.
// (The two-revolution march of engine 0.3.5 and before differed by up to 4e-7 of the residual.)
TEST(PeriodicMemory, DoesNotDependOnWhereTheRevolutionStarts) {
  const test::BladeSetup<inflow::UniformInflow> setup(test::baselineRotor(), 0.005, 0.0);
  const aeroelastic::OperatingPoint hover{0.2, 0.0, 0.0, 0.0, 0.0};
  auto original = setup.system(hover, 0.0);
  auto shifted = setup.system(hover, 0.0);
  const auto points = trajectory(original.size());
  const std::size_t count = points.size(), m = 37;
  auto moved = points;
  for (std::size_t k = 0; k < count; ++k) {
    const response::ModalPoint& from = points[(k + m) % count];
    moved[k].p = from.p;
    moved[k].pd = from.pd;
    moved[k].pdd = from.pdd;
  }
  original.beginIteration(points);
  shifted.beginIteration(moved);
  for (const std::size_t k : {std::size_t{0}, std::size_t{5}, std::size_t{50}, count - 1}) {
    const Eigen::VectorXd a = original.residual(points[(k + m) % count], false).r;
    const Eigen::VectorXd b = shifted.residual(moved[k], false).r;
    EXPECT_LT((a - b).norm(), 1e-12 * a.norm()) << k << ": " << (a - b).norm() / a.norm();
  }
}

namespace {

// The blade system as the solver sees it, with its memory tangents withheld (ModalSystem's
// default: none) or passed on and counted.
class Forwarding final : public response::ModalSystem {
 public:
  Forwarding(aeroelastic::BladeResponseSystem& system, bool memory_tangents)
      : system_(system), memory_tangents_(memory_tangents) {}
  Eigen::Index size() const override { return system_.size(); }
  const Eigen::MatrixXd& mass() const override { return system_.mass(); }
  const Eigen::MatrixXd& damping() const override { return system_.damping(); }
  const Eigen::MatrixXd& stiffness() const override { return system_.stiffness(); }
  response::ModalResidual residual(const response::ModalPoint& point,
                                   bool tangents) const override {
    return system_.residual(point, tangents);
  }
  void beginIteration(const std::vector<response::ModalPoint>& trajectory) override {
    system_.beginIteration(trajectory);
  }
  response::MemoryLinearisation memoryLinearisation(
      const std::vector<response::ModalPoint>& trajectory) const override {
    ++builds;
    return memory_tangents_ ? system_.memoryLinearisation(trajectory)
                            : response::MemoryLinearisation{};
  }
  mutable int builds = 0;  // memory-tangent builds asked for

 private:
  aeroelastic::BladeResponseSystem& system_;
  bool memory_tangents_;
};

}  // namespace

// FetOptions::first_jacobian_memory_tangents = false leaves the memory tangents out of the first
// Jacobian of a solve from rest only: the solver asks for them once fewer, and the solution is
// the same to the solver's tolerance.
TEST(MemoryTangents, TheFirstJacobianFromRestCanLeaveThemOut) {
  const UnsteadyBlade setup;
  response::FetOptions options;
  options.elements = 16;
  options.jacobian_interval = 3;
  auto with_system = setup.system();
  Forwarding with(with_system, true);
  const auto all = response::FetSolver(options).solve(with, nullptr);
  options.first_jacobian_memory_tangents = false;
  auto later_system = setup.system();
  Forwarding later(later_system, true);
  const auto skipped = response::FetSolver(options).solve(later, nullptr);
  ASSERT_TRUE(all.report().converged) << all.report().summary();
  ASSERT_TRUE(skipped.report().converged) << skipped.report().summary();
  ASSERT_GE(with.builds, 2);
  EXPECT_EQ(later.builds, with.builds - 1);
  const double scale = all.nodalValues().cwiseAbs().maxCoeff();
  EXPECT_LT((skipped.nodalValues() - all.nodalValues()).cwiseAbs().maxCoeff(), 1e-7 * scale);
}

// A solve from rest that converges before its Jacobian is rebuilt leaves one without the memory
// tangents in the cache; the next solve does not reuse it but builds its own, with them.
TEST(MemoryTangents, ACachedJacobianWithoutThemIsNotReused) {
  const UnsteadyBlade setup;
  response::FetOptions cold;
  cold.elements = 16;
  cold.jacobian_interval = 50;  // no rebuild before convergence
  cold.first_jacobian_memory_tangents = false;
  response::FetJacobianCache cache;
  auto first_system = setup.system();
  Forwarding first(first_system, true);
  const auto rest = response::FetSolver(cold).solve(first, nullptr, &cache);
  ASSERT_TRUE(rest.report().converged) << rest.report().summary();
  ASSERT_EQ(first.builds, 0);
  ASSERT_TRUE(cache.valid);
  EXPECT_FALSE(cache.memory_tangents);
  // Local tangents only: the Jacobian is a block band, factorised sparse.
  EXPECT_EQ(cache.lu.structure(), response::JacobianFactor::Structure::kBanded);
  response::FetOptions warm = cold;
  warm.first_jacobian_memory_tangents = true;
  auto second_system = setup.system();
  Forwarding second(second_system, true);
  const auto again = response::FetSolver(warm).solve(second, &rest, &cache);
  ASSERT_TRUE(again.report().converged) << again.report().summary();
  EXPECT_EQ(second.builds, 1);
  EXPECT_TRUE(cache.memory_tangents);
  EXPECT_EQ(cache.lu.structure(), response::JacobianFactor::Structure::kDense);
}

// The FET solver puts the memory blocks where they belong in its Jacobian: full Newton with them
// converges from rest in a few iterations, as with a consistent Jacobian, and in fewer than
// without them (the memory then lags one iteration behind and Newton converges linearly).
TEST(MemoryTangents, FetNewtonWithThemConvergesFast) {
  const UnsteadyBlade setup;
  response::FetOptions options;
  options.elements = 16;
  const response::FetSolver solver(options);
  auto with = setup.system();
  const auto consistent = solver.solve(with, nullptr);
  auto plain = setup.system();
  Forwarding without(plain, false);
  const auto lagged = solver.solve(without, nullptr);
  ASSERT_TRUE(consistent.report().converged) << consistent.report().summary();
  EXPECT_LE(consistent.report().iterations, 6) << consistent.report().summary();
  EXPECT_GT(lagged.report().iterations, consistent.report().iterations + 2)
      << lagged.report().summary();
}
