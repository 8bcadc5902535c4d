// Finite element in time (FetSolver): linear systems against their closed-form periodic solution,
// a Mathieu-type system under mesh refinement, Newton convergence on nonlinear systems (in p and
// in p''), the interpolation of PeriodicSolution, warm starts, bad options and failing systems.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <complex>
#include <iostream>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <utility>
#include <vector>

#include "rotorstudio/input_error.hpp"
#include "rotorstudio/response/fet_solver.hpp"
#include "support/modal_test_systems.hpp"

namespace {

namespace response = rotorstudio::response;
using Eigen::MatrixXd;
using Eigen::VectorXd;
using std::numbers::pi;

using rotorstudio::test::chainStiffness;
using rotorstudio::test::ClosedForm;
using rotorstudio::test::forcing;
using rotorstudio::test::Harmonic;

// M p'' + C p' + K p = sum of harmonics, plus optional nonlinear terms in f supplied by
// subclasses through extra() (f = forcing + extra, with the tangents of -extra).
class TestSystem : public response::ModalSystem {
 public:
  TestSystem(MatrixXd m, MatrixXd c, MatrixXd k, std::vector<Harmonic> harmonics)
      : m_(std::move(m)), c_(std::move(c)), k_(std::move(k)), harmonics_(std::move(harmonics)) {}

  Eigen::Index size() const override { return m_.rows(); }
  const MatrixXd& mass() const override { return m_; }
  const MatrixXd& damping() const override { return c_; }
  const MatrixXd& stiffness() const override { return k_; }

  response::ModalResidual residual(const response::ModalPoint& x, bool tangents) const override {
    ++evaluations;
    response::ModalResidual out;
    out.r = m_ * x.pdd + c_ * x.pd + k_ * x.p - forcing(harmonics_, x.psi, size());
    if (tangents) {
      out.dr_dp = k_;
      out.dr_dpd = c_;
      out.dr_dpdd = m_;
    }
    addNonlinear(x, tangents, out);
    return out;
  }

  void beginIteration(const std::vector<response::ModalPoint>& trajectory) override {
    ++iterations_begun;
    trajectory_size = trajectory.size();
    first_point = trajectory.front();
    ascending = true;
    for (std::size_t i = 1; i < trajectory.size(); ++i)
      ascending = ascending && trajectory[i].psi > trajectory[i - 1].psi;
  }

  mutable int evaluations = 0;
  int iterations_begun = 0;
  std::size_t trajectory_size = 0;
  response::ModalPoint first_point;  // of the last trajectory
  bool ascending = false;

 protected:
  // Adds -f_nonlinear to out.r and its tangents.
  virtual void addNonlinear(const response::ModalPoint&, bool, response::ModalResidual&) const {}

 private:
  MatrixXd m_, c_, k_;
  std::vector<Harmonic> harmonics_;
};

// p'' + c p' + k p + eps p^3 = F cos psi per coordinate, coordinates coupled through K.
class Duffing : public TestSystem {
 public:
  Duffing(Eigen::Index n, double eps)
      : TestSystem(MatrixXd::Identity(n, n), 0.1 * MatrixXd::Identity(n, n), chainStiffness(n),
                   {{1, VectorXd::LinSpaced(n, 0.5, 0.2), VectorXd::Zero(n)}}),
        eps_(eps) {}

 protected:
  void addNonlinear(const response::ModalPoint& x, bool tangents,
                    response::ModalResidual& out) const override {
    out.r += eps_ * x.p.array().cube().matrix();
    if (tangents)
      out.dr_dp.diagonal() += 3.0 * eps_ * x.p.array().square().matrix();
  }

 private:
  double eps_;
};

// The largest difference of p between two responses at `count` azimuths, over the peak of b.
double relativeDifference(const response::PeriodicResponse& a, const response::PeriodicResponse& b,
                          int count = 72) {
  double difference = 0.0, peak = 0.0;
  const auto pa = a.sample(count), pb = b.sample(count);
  for (std::size_t k = 0; k < pa.size(); ++k) {
    difference = std::max(difference, (pa[k].p - pb[k].p).lpNorm<Eigen::Infinity>());
    peak = std::max(peak, pb[k].p.lpNorm<Eigen::Infinity>());
  }
  EXPECT_TRUE(std::isfinite(difference)) << difference;
  return difference / peak;
}

response::FetOptions mesh(int elements, int order = 5) {
  response::FetOptions options;
  options.elements = elements;
  options.order = order;
  return options;
}

// Three coupled coordinates: one lightly damped (zeta about 0.006), a gyroscopic (skew) part in
// C, forcing F cos psi + G sin 2 psi.
struct LinearCase {
  MatrixXd m{{1.0, 0.1, 0.0}, {0.1, 1.5, 0.0}, {0.0, 0.0, 0.8}};
  MatrixXd c{{0.02, 0.3, 0.0}, {-0.3, 0.4, 0.05}, {0.0, -0.05, 0.3}};
  MatrixXd k{{2.5, 0.2, 0.0}, {0.2, 7.0, 0.4}, {0.0, 0.4, 12.0}};
  std::vector<Harmonic> harmonics{{1, VectorXd{{1.0, 0.5, -0.3}}, VectorXd::Zero(3)},
                                  {2, VectorXd::Zero(3), VectorXd{{0.2, -0.4, 0.6}}}};
};

// The largest error of p over the peak, at the element end nodes, at all nodes and at 72 azimuths.
struct Errors {
  double ends = 0.0, nodes = 0.0, sampled = 0.0;
};

Errors errorsAgainst(const ClosedForm& exact, const response::PeriodicSolution& solution) {
  Errors e;
  double peak = 0.0;
  for (Eigen::Index g = 0; g < solution.nodeCount(); ++g) {
    const Eigen::VectorXd expected = exact.at(solution.nodeAzimuth(g), 0);
    const double error = (solution.nodalValues().col(g) - expected).lpNorm<Eigen::Infinity>();
    peak = std::max(peak, expected.lpNorm<Eigen::Infinity>());
    e.nodes = std::max(e.nodes, error);
    if (g % solution.order() == 0)
      e.ends = std::max(e.ends, error);
  }
  for (const auto& point : solution.sample(72))
    e.sampled = std::max(e.sampled, (point.p - exact.at(point.psi, 0)).lpNorm<Eigen::Infinity>());
  EXPECT_TRUE(std::isfinite(e.sampled) && std::isfinite(e.nodes) && std::isfinite(e.ends));
  return {e.ends / peak, e.nodes / peak, e.sampled / peak};
}

TEST(Fet, LinearSystemMatchesClosedFormInOneIteration) {
  const LinearCase lc;
  const ClosedForm exact(lc.m, lc.c, lc.k, lc.harmonics);
  for (const int elements : {8, 24}) {
    TestSystem system(lc.m, lc.c, lc.k, lc.harmonics);
    const response::PeriodicSolution solution = response::FetSolver(mesh(elements)).solve(system);
    ASSERT_TRUE(solution.report().converged) << solution.report().summary();
    EXPECT_EQ(solution.report().iterations, 1);
    EXPECT_LT(solution.report().residual, 1e-12);
    EXPECT_TRUE(system.ascending);
    EXPECT_EQ(system.trajectory_size, static_cast<std::size_t>(elements * 7));
    const Errors e = errorsAgainst(exact, solution);
    std::cout << "linear, Nt " << elements << ": error at element ends " << e.ends << ", at nodes "
              << e.nodes << ", at 72 azimuths " << e.sampled << "\n";
    // Element ends are superconvergent; between them the error is O(h^(r+1)).
    EXPECT_LT(e.ends, elements == 8 ? 5e-8 : 1e-11);
    EXPECT_LT(e.sampled, elements == 8 ? 1e-5 : 1e-8);
  }
}

// The linear case with a periodic stiffness K1 cos psi moved into f: f = F - K1 cos psi p.
class Mathieu : public TestSystem {
 public:
  Mathieu() : TestSystem(LinearCase().m, LinearCase().c, LinearCase().k, LinearCase().harmonics) {}

 protected:
  void addNonlinear(const response::ModalPoint& x, bool tangents,
                    response::ModalResidual& out) const override {
    out.r += std::cos(x.psi) * (k1_ * x.p);
    if (tangents)
      out.dr_dp += std::cos(x.psi) * k1_;
  }

 private:
  MatrixXd k1_{{0.8, 0.1, 0.0}, {0.1, 1.5, 0.0}, {0.0, 0.0, 2.0}};
};

// p'' + 0.1 p' + 2.5 p = F cos psi - eps p^2 p'': f nonlinear in p''.
class InertialNonlinear : public TestSystem {
 public:
  explicit InertialNonlinear(double eps)
      : TestSystem(MatrixXd::Identity(1, 1), MatrixXd::Constant(1, 1, 0.1),
                   MatrixXd::Constant(1, 1, 2.5),
                   {{1, VectorXd::Constant(1, 0.6), VectorXd::Zero(1)}}),
        eps_(eps) {}

 protected:
  void addNonlinear(const response::ModalPoint& x, bool tangents,
                    response::ModalResidual& out) const override {
    const VectorXd p2 = x.p.array().square().matrix();
    out.r += eps_ * p2.cwiseProduct(x.pdd);
    if (tangents) {
      out.dr_dp.diagonal() += 2.0 * eps_ * x.p.cwiseProduct(x.pdd);
      out.dr_dpdd.diagonal() += eps_ * p2;
    }
  }

 private:
  double eps_;
};

TEST(Fet, MathieuSystemConvergesUnderRefinement) {
  Mathieu system;
  const auto reference = response::FetSolver(mesh(64)).solve(system);
  ASSERT_TRUE(reference.report().converged) << reference.report().summary();
  const auto coarse = response::FetSolver(mesh(8)).solve(system);
  ASSERT_TRUE(coarse.report().converged) << coarse.report().summary();
  EXPECT_EQ(coarse.report().iterations, 1);  // linear in p: one correction
  // O(h^6) between the nodes: 1.6e-5 at Nt = 8, below 1e-8 from Nt = 32 on.
  EXPECT_LT(relativeDifference(coarse, reference), 3e-5);
  const auto fine = response::FetSolver(mesh(32)).solve(system);
  EXPECT_LT(relativeDifference(fine, reference), 1e-8);

  std::vector<double> errors;
  for (const int elements : {2, 4, 8, 16}) {
    errors.push_back(
        relativeDifference(response::FetSolver(mesh(elements)).solve(system), reference));
  }
  for (std::size_t i = 1; i < errors.size(); ++i) {
    const double order = std::log2(errors[i - 1] / errors[i]);
    std::cout << "Mathieu: Nt " << (2 << i) << " error " << errors[i] << ", observed order "
              << order << "\n";
    EXPECT_LT(errors[i], errors[i - 1]);
    if (i >= 2) {  // asymptotic from Nt = 4 on
      EXPECT_GT(order, 5.5);
    }
  }
}

TEST(Fet, DuffingConvergesQuadratically) {
  Duffing system(3, 0.2);
  response::FetOptions options;
  options.tolerance = 1e-10;
  const auto solution = response::FetSolver(options).solve(system);
  ASSERT_TRUE(solution.report().converged) << solution.report().summary();
  EXPECT_LE(solution.report().iterations, 6) << solution.report().summary();
  EXPECT_GE(solution.report().iterations, 2);  // nonlinear: more than the linear solve
  EXPECT_LT(solution.report().residual, 1e-10);
  EXPECT_EQ(system.iterations_begun, solution.report().iterations + 1);

  // Modified Newton (the Jacobian of the first iteration only) also converges, more slowly.
  options.jacobian_interval = 1000;
  options.slow_convergence_ratio = 1e6;
  Duffing again(3, 0.2);
  const auto modified = response::FetSolver(options).solve(again);
  ASSERT_TRUE(modified.report().converged) << modified.report().summary();
  EXPECT_GT(modified.report().iterations, solution.report().iterations);
  EXPECT_LT(relativeDifference(modified, solution), 1e-9);
}

// A Duffing system that counts the tangents asked of it.
class Counting final : public Duffing {
 public:
  using Duffing::Duffing;
  response::ModalResidual residual(const response::ModalPoint& x, bool tangents) const override {
    tangent_calls += tangents ? 1 : 0;
    return Duffing::residual(x, tangents);
  }
  mutable int tangent_calls = 0;
};

// A solve of the counting Duffing system from rest, and the tangents it asked for.
struct CountedSolve {
  response::PeriodicSolution solution;
  int tangent_calls;
};
CountedSolve countedSolve(const response::FetOptions& options) {
  Counting system(3, 0.6);
  auto solution = response::FetSolver(options).solve(system);
  EXPECT_TRUE(solution.report().converged) << solution.report().summary();
  return {std::move(solution), system.tangent_calls};
}

// The counted solves with tangents at every point and with `coarser` applied to the options, and
// the point count; the two solutions agree.
struct Sampling {
  CountedSolve every, coarser;
  int points;
};
Sampling againstEveryPoint(void (*coarser)(response::FetOptions&)) {
  response::FetOptions options;
  options.tolerance = 1e-10;
  CountedSolve every = countedSolve(options);
  coarser(options);
  CountedSolve changed = countedSolve(options);
  EXPECT_LT(relativeDifference(changed.solution, every.solution), 1e-9);
  return {std::move(every), std::move(changed), options.elements * options.quadraturePoints()};
}

// Tangent sampling: tangents at every third quadrature point, interpolated in between, give an
// approximate Jacobian; the solution is the exact-Jacobian one and the tangent requests drop.
TEST(Fet, SampledTangentsConvergeToTheSameSolution) {
  const Sampling s = againstEveryPoint([](response::FetOptions& o) { o.tangent_stride = 3; });
  const int exact_iterations = s.every.solution.report().iterations;
  const int sampled_iterations = s.coarser.solution.report().iterations;
  EXPECT_LE(sampled_iterations, exact_iterations + 2);
  EXPECT_EQ(s.every.tangent_calls, s.points * (exact_iterations + 1));
  EXPECT_EQ(s.coarser.tangent_calls, (s.points + 2) / 3 * (sampled_iterations + 1));
}

// FetOptions::first_jacobian_tangent_stride samples the first Jacobian of a solve from rest
// more coarsely (every fourth point here) and leaves the later ones, and the solution, as they
// are.
TEST(Fet, TheFirstJacobianCanBeSampledMoreCoarsely) {
  const Sampling s =
      againstEveryPoint([](response::FetOptions& o) { o.first_jacobian_tangent_stride = 4; });
  EXPECT_EQ(s.coarser.tangent_calls,
            (s.points + 3) / 4 + s.points * s.coarser.solution.report().iterations);
}

TEST(Fet, NonlinearInAccelerationUsesTheSecondDerivativeChain) {
  InertialNonlinear system(0.5);
  response::FetOptions options;
  options.tolerance = 1e-10;
  const auto solution = response::FetSolver(options).solve(system);
  ASSERT_TRUE(solution.report().converged) << solution.report().summary();
  EXPECT_LE(solution.report().iterations, 6) << solution.report().summary();
  options.elements = 32;
  const auto fine = response::FetSolver(options).solve(system);
  EXPECT_LT(relativeDifference(solution, fine), 1e-5);
  // The strong form holds along the interpolated solution, up to the discretisation error.
  double worst = 0.0;
  for (const auto& point : fine.sample(50))
    worst = std::max(worst, system.residual(point, false).r.lpNorm<Eigen::Infinity>());
  EXPECT_LT(worst, 1e-6);
  // And the nonlinear term matters: the solution differs from the eps = 0 one.
  InertialNonlinear linear(0.0);
  EXPECT_GT(relativeDifference(response::FetSolver(options).solve(linear), fine), 1e-3);
}

TEST(Fet, SolutionIsPeriodicAndInterpolatesItsNodes) {
  Duffing system(2, 0.2);
  const auto solution = response::FetSolver(mesh(6, 4)).solve(system);
  ASSERT_TRUE(solution.report().converged);
  EXPECT_EQ(solution.nodeCount(), 24);
  EXPECT_EQ(solution.at(0.0).p, solution.at(2.0 * pi).p);
  EXPECT_EQ(solution.at(-0.3).p, solution.at(2.0 * pi - 0.3).p);
  EXPECT_LT((solution.at(2.0 * pi - 1e-12).p - solution.at(0.0).p).norm(), 1e-10);
  for (Eigen::Index g = 0; g < solution.nodeCount(); ++g) {
    const auto point = solution.at(solution.nodeAzimuth(g));
    EXPECT_LT((point.p - solution.nodalValues().col(g)).lpNorm<Eigen::Infinity>(), 1e-14) << g;
  }
  // p is continuous at element ends (C0), its derivative nearly so for a converged solution.
  const double h = 2.0 * pi / 6.0;
  for (int e = 1; e < 6; ++e) {
    EXPECT_LT((solution.at(e * h - 1e-13).p - solution.at(e * h).p).norm(), 1e-11);
    EXPECT_LT((solution.at(e * h - 1e-13).pd - solution.at(e * h).pd).norm(), 1e-3);
  }
  const auto samples = solution.sample(10);
  ASSERT_EQ(samples.size(), std::size_t{10});
  EXPECT_DOUBLE_EQ(samples[5].psi, pi);
}

TEST(Fet, WarmStartFromAConvergedSolution) {
  Duffing system(3, 0.2);
  const auto cold = response::FetSolver().solve(system);
  ASSERT_TRUE(cold.report().converged);
  const auto warm = response::FetSolver().solve(system, &cold);
  ASSERT_TRUE(warm.report().converged) << warm.report().summary();
  EXPECT_EQ(warm.report().iterations, 0);
  // A start on another mesh is interpolated to this one.
  const auto other = response::FetSolver(mesh(5, 3)).solve(system, &cold);
  ASSERT_TRUE(other.report().converged);
  EXPECT_LT(other.report().iterations, cold.report().iterations);
  Duffing wrong(2, 0.2);
  EXPECT_THROW(response::FetSolver().solve(wrong, &cold), std::invalid_argument);
}

std::string badField(const response::FetOptions& options) {
  try {
    response::FetSolver solver(options);
  } catch (const rotorstudio::InputError& e) {
    return e.key();
  }
  return "";
}

TEST(Fet, InvalidOptionsNameTheField) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  response::FetOptions o;
  EXPECT_EQ(badField(o), "");
  o = {};
  o.elements = 0;
  EXPECT_EQ(badField(o), "elements");
  o = {};
  o.order = 0;
  EXPECT_EQ(badField(o), "order");
  o = {};
  o.quadrature_points = 5;  // below order + 1
  EXPECT_EQ(badField(o), "quadrature_points");
  o = {};
  o.tolerance = 0.0;
  EXPECT_EQ(badField(o), "tolerance");
  o = {};
  o.tolerance = nan;
  EXPECT_EQ(badField(o), "tolerance");
  o = {};
  o.residual_tolerance = -1.0;
  EXPECT_EQ(badField(o), "residual_tolerance");
  o = {};
  o.change_floor = nan;
  EXPECT_EQ(badField(o), "change_floor");
  o = {};
  o.max_iterations = 0;
  EXPECT_EQ(badField(o), "max_iterations");
  o = {};
  o.jacobian_interval = 0;
  EXPECT_EQ(badField(o), "jacobian_interval");
  o = {};
  o.tangent_stride = 0;
  EXPECT_EQ(badField(o), "tangent_stride");
  o = {};
  o.first_jacobian_tangent_stride = -1;
  EXPECT_EQ(badField(o), "first_jacobian_tangent_stride");
  o = {};
  o.slow_convergence_ratio = nan;
  EXPECT_EQ(badField(o), "slow_convergence_ratio");
}

// Returns NaN (or throws) once p grows beyond a threshold.
class Failing : public Duffing {
 public:
  explicit Failing(bool throws) : Duffing(2, 0.2), throws_(throws) {}

 protected:
  void addNonlinear(const response::ModalPoint& x, bool tangents,
                    response::ModalResidual& out) const override {
    Duffing::addNonlinear(x, tangents, out);
    if (x.p.norm() > 0.01) {
      if (throws_)
        throw std::runtime_error("unphysical state");
      out.r(0) = std::numeric_limits<double>::quiet_NaN();
    }
  }

 private:
  bool throws_;
};

TEST(Fet, FailingSystemIsReportedNotPropagated) {
  for (const bool throws : {false, true}) {
    Failing system(throws);
    const auto solution = response::FetSolver().solve(system);
    EXPECT_FALSE(solution.report().converged);
    EXPECT_FALSE(solution.report().reason.empty());
    EXPECT_TRUE(solution.nodalValues().allFinite());
    EXPECT_TRUE(std::isfinite(solution.report().change) &&
                std::isfinite(solution.report().residual));
    for (const auto& point : solution.sample(16))
      EXPECT_TRUE(point.p.allFinite() && point.pd.allFinite() && point.pdd.allFinite());
    std::cout << solution.report().summary() << "\n";
  }
}

// A coordinate without mass, damping or stiffness but forced makes the Jacobian singular: a solve
// that starts with a valid cached Jacobian (of a regular system) stalls, rebuilds, reports the
// singular Jacobian and leaves the cache invalid; the next solve of the regular system with that
// cache builds its own Jacobian and converges.
TEST(Fet, SingularJacobianIsReportedAndInvalidatesTheCache) {
  const std::vector<Harmonic> harmonics = {{1, VectorXd::Ones(2), VectorXd::Zero(2)}};
  const MatrixXd m = MatrixXd::Identity(2, 2), c = 0.1 * m, k = 2.0 * m;
  TestSystem regular(m, c, k, harmonics);
  MatrixXd m0 = m, c0 = c, k0 = k;
  m0(1, 1) = c0(1, 1) = k0(1, 1) = 0.0;
  TestSystem singular(m0, c0, k0, harmonics);
  response::FetJacobianCache cache;
  const response::FetSolver solver;
  const auto first = solver.solve(regular, nullptr, &cache);
  ASSERT_TRUE(first.report().converged) << first.report().summary();
  ASSERT_TRUE(cache.valid);
  const auto failed = solver.solve(singular, &first, &cache);
  EXPECT_FALSE(failed.report().converged);
  EXPECT_NE(failed.report().reason.find("singular Jacobian"), std::string::npos)
      << failed.report().summary();
  EXPECT_TRUE(failed.nodalValues().allFinite());
  EXPECT_FALSE(cache.valid);
  TestSystem again(m, c, k, harmonics);
  const auto solved = solver.solve(again, &first, &cache);
  EXPECT_TRUE(solved.report().converged) << solved.report().summary();
  EXPECT_TRUE(cache.valid);
  EXPECT_LT((solved.nodalValues() - first.nodalValues()).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Fet, IterationCapIsReported) {
  Duffing system(3, 0.2);
  response::FetOptions options;
  options.max_iterations = 1;
  const auto solution = response::FetSolver(options).solve(system);
  EXPECT_FALSE(solution.report().converged);
  EXPECT_EQ(solution.report().iterations, 1);
  EXPECT_NE(solution.report().reason.find("no convergence"), std::string::npos);
}

// A looser solve (both tolerances times the looseness) stops earlier on the same iteration path,
// within its looser tolerance of the tight solution; a looseness below 1 or not finite is refused.
TEST(Fet, ALooserSolveStopsEarlierWithinItsTolerance) {
  response::FetOptions options;
  options.tolerance = 1e-10;
  options.residual_tolerance = 1e-10;
  options.jacobian_interval = 1000;  // modified Newton: linear convergence, one step per decade
  options.slow_convergence_ratio = 1e6;
  const response::FetSolver solver(options);
  Duffing tight_system(3, 0.2), loose_system(3, 0.2);
  const auto tight = solver.solve(tight_system);
  const auto loose = solver.solve(loose_system, nullptr, nullptr, 1e4);
  ASSERT_TRUE(tight.report().converged) << tight.report().summary();
  ASSERT_TRUE(loose.report().converged) << loose.report().summary();
  EXPECT_LT(loose.report().iterations, tight.report().iterations);
  EXPECT_LT(loose.report().change, 1e-6);
  EXPECT_GT(relativeDifference(loose, tight), 0.0);
  EXPECT_LT(relativeDifference(loose, tight), 1e-6);
  Duffing system(3, 0.2);
  for (const double bad : {0.5, 0.0, -1.0, std::numeric_limits<double>::quiet_NaN(),
                           std::numeric_limits<double>::infinity()}) {
    EXPECT_THROW(solver.solve(system, nullptr, nullptr, bad), std::invalid_argument) << bad;
  }
}

// Tight tolerances and the first Jacobian kept for the whole solve (modified Newton), so that
// the corrections contract at a steady rate.
response::FetOptions modifiedNewtonOptions() {
  response::FetOptions options;
  options.tolerance = 1e-10;
  options.residual_tolerance = 1e-10;
  options.jacobian_interval = 1000;
  options.slow_convergence_ratio = 1e6;
  return options;
}

// Stopping on the estimated error (FetOptions::estimated_stop): with modified Newton (linear
// convergence) the solve ends one residual assembly earlier, on the iterate the measured stop
// returns one iteration later, and the system last saw that iterate's trajectory. The cache keeps
// the Jacobian's rate for the next solve, whose first correction may then end it.
TEST(Fet, EstimatedStopSavesTheLastAssembly) {
  response::FetOptions options = modifiedNewtonOptions();
  Duffing measured_system(3, 0.2);
  const auto measured = response::FetSolver(options).solve(measured_system);
  options.estimated_stop = true;
  const response::FetSolver solver(options);
  Duffing estimated_system(3, 0.2);
  response::FetJacobianCache cache;
  const auto estimated = solver.solve(estimated_system, nullptr, &cache);
  ASSERT_TRUE(measured.report().converged) << measured.report().summary();
  ASSERT_TRUE(estimated.report().converged) << estimated.report().summary();
  ASSERT_GE(measured.report().iterations, 4);
  EXPECT_EQ(estimated.report().iterations, measured.report().iterations);
  EXPECT_LT(estimated.report().change, options.tolerance);
  EXPECT_LT(relativeDifference(estimated, measured), 1e-12);
  const int points = options.elements * options.quadraturePoints();
  EXPECT_EQ(measured_system.evaluations, points * (measured.report().iterations + 1));
  EXPECT_EQ(estimated_system.evaluations, points * estimated.report().iterations);
  EXPECT_EQ(estimated_system.iterations_begun, measured_system.iterations_begun);
  const Eigen::VectorXd returned = estimated.at(estimated_system.first_point.psi).p;
  EXPECT_LT((estimated_system.first_point.p - returned).lpNorm<Eigen::Infinity>(), 1e-14);
  EXPECT_GT(cache.rate, 0.0);
  EXPECT_LT(cache.rate, 0.5);
  // A system without memory keeps its Jacobian a block band: factorised sparse.
  EXPECT_EQ(cache.lu.structure(), response::JacobianFactor::Structure::kBanded);

  // From the converged solution of a slightly different system, the cached Jacobian's rate lets
  // the first correction end the solve.
  Duffing again(3, 0.2 + 1e-8);
  const auto warm = solver.solve(again, &estimated, &cache);
  ASSERT_TRUE(warm.report().converged) << warm.report().summary();
  EXPECT_EQ(warm.report().iterations, 1);
  EXPECT_EQ(again.evaluations, points);
  EXPECT_LT(relativeDifference(warm, measured), 1e-9);

  // A system that fails in that last march is reported, not propagated.
  class FailingMarch final : public Duffing {
   public:
    explicit FailingMarch(int fail_at) : Duffing(3, 0.2), fail_at_(fail_at) {}
    void beginIteration(const std::vector<response::ModalPoint>& trajectory) override {
      Duffing::beginIteration(trajectory);
      if (iterations_begun == fail_at_)
        throw std::runtime_error("memory diverged");
    }

   private:
    int fail_at_;
  };
  FailingMarch failing(estimated_system.iterations_begun);
  const auto failed = solver.solve(failing);
  EXPECT_FALSE(failed.report().converged);
  EXPECT_NE(failed.report().reason.find("after iteration"), std::string::npos)
      << failed.report().reason;
}

// With march_returned_solution off, an estimated stop returns the same solution without giving
// the system its trajectory: the system keeps the last assembly's (the evaluation's hub loads
// then use that memory, docs/evaluation.md).
TEST(Fet, EstimatedStopCanLeaveTheSystemAtTheLastAssembly) {
  response::FetOptions options = modifiedNewtonOptions();
  options.estimated_stop = true;
  Duffing marched(3, 0.2);
  const auto with_march = response::FetSolver(options).solve(marched);
  options.march_returned_solution = false;
  Duffing unmarched(3, 0.2);
  const auto without = response::FetSolver(options).solve(unmarched);
  ASSERT_TRUE(with_march.report().converged) << with_march.report().summary();
  ASSERT_TRUE(without.report().converged) << without.report().summary();
  // The same solution, one trajectory fewer given to the system.
  EXPECT_EQ(relativeDifference(without, with_march), 0.0);
  EXPECT_EQ(unmarched.iterations_begun, marched.iterations_begun - 1);
  EXPECT_EQ(unmarched.evaluations, marched.evaluations);
  // The system holds the trajectory of the last assembly: the iterate before the last
  // correction, which a solve stopped one correction earlier returns.
  ASSERT_GE(without.report().iterations, 2);
  options.estimated_stop = false;
  options.max_iterations = without.report().iterations - 1;
  Duffing earlier_system(3, 0.2);
  const auto earlier = response::FetSolver(options).solve(earlier_system);
  EXPECT_FALSE(earlier.report().converged);  // stopped at the cap, one correction short
  EXPECT_EQ(earlier.report().iterations, without.report().iterations - 1);
  const double psi = unmarched.first_point.psi;
  EXPECT_LT((unmarched.first_point.p - earlier.at(psi).p).lpNorm<Eigen::Infinity>(), 1e-14);
  EXPECT_GT((unmarched.first_point.p - without.at(psi).p).lpNorm<Eigen::Infinity>(), 0.0);
}

}  // namespace

// The natural monotonicity test (fet_solver.hpp): a reused Jacobian whose correction leads to a
// state the system cannot be evaluated at is rebuilt at the iterate before. The cache holds the
// Jacobian of a system with 0.3 times the stiffness (dynamic stiffness 0.2 against 3 at 1/rev):
// its first correction from rest is about 15 times the solution, beyond twice the solution's peak,
// where this system's residual is NaN. Without the test that NaN ended the solve at iteration 1;
// with it the correction is undone, the Jacobian rebuilt at rest, and the linear system is solved
// by the next correction.
TEST(Fet, AReusedJacobianWhoseCorrectionFailsIsRebuiltBeforeIt) {
  const MatrixXd m = MatrixXd::Identity(2, 2), c = 0.1 * m, k = 4.0 * m;
  const std::vector<Harmonic> harmonics = {{1, VectorXd{{1.0, 0.5}}, VectorXd::Zero(2)}};
  rotorstudio::test::CubicOscillator softer(m, c, 0.3 * k, harmonics, 0.0);
  rotorstudio::test::CubicOscillator plain(m, c, k, harmonics, 0.0);
  const auto reference = response::FetSolver().solve(plain);
  ASSERT_TRUE(reference.report().converged);
  const double peak = reference.nodalValues().cwiseAbs().maxCoeff();
  rotorstudio::test::CubicOscillator system(m, c, k, harmonics, 0.0, 2.0 * peak);
  const response::FetSolver solver(modifiedNewtonOptions());
  response::FetJacobianCache cache;
  ASSERT_TRUE(solver.solve(softer, nullptr, &cache).report().converged);
  ASSERT_TRUE(cache.valid);
  const auto solved = solver.solve(system, nullptr, &cache);
  ASSERT_TRUE(solved.report().converged) << solved.report().summary();
  EXPECT_LE(solved.report().iterations, 3);
  EXPECT_TRUE(cache.valid);
  EXPECT_LT(relativeDifference(solved, reference), 1e-12);
}
