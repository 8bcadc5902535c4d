// MemoryLinearisation (memory_linearisation.hpp): its blocks are those of the recursion marched to
// its periodic state, and the FET solver's sweep puts them into its Jacobian exactly: a linear
// system with memory converges in one Newton correction.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "rotorstudio/response/fet_solver.hpp"
#include "rotorstudio/response/memory_linearisation.hpp"
#include "rotorstudio/response/modal_system.hpp"

using namespace rotorstudio;

namespace {

constexpr Eigen::Index kModes = 2;
constexpr Eigen::Index kMemory = 3;

// The recursion's ingredients as smooth functions of the azimuth, for three memory variables: one
// that decays slowly, one that decays fast and is reset (decay 0) over psi in [3.0, 3.25), and one
// that forgets nothing (decay 1).
Eigen::VectorXd decayAt(double psi) {
  Eigen::VectorXd d(kMemory);
  d << 0.85 + 0.1 * std::sin(psi), psi >= 3.0 && psi < 3.25 ? 0.0 : 0.3, 1.0;
  return d;
}
Eigen::MatrixXd inputAt(double psi) {
  Eigen::MatrixXd in(kMemory, 2 * kModes);
  for (Eigen::Index v = 0; v < kMemory; ++v)
    for (Eigen::Index c = 0; c < 2 * kModes; ++c)
      in(v, c) = 0.1 * std::cos(psi + 0.7 * static_cast<double>(v) + 1.3 * static_cast<double>(c));
  return in;
}
Eigen::MatrixXd outputAt(double psi) {
  Eigen::MatrixXd out(kModes, kMemory);
  for (Eigen::Index i = 0; i < kModes; ++i)
    for (Eigen::Index v = 0; v < kMemory; ++v)
      out(i, v) = 0.3 * std::sin(static_cast<double>(v + 1) * psi + static_cast<double>(i));
  return out;
}
Eigen::MatrixXd directAt(double psi) {
  Eigen::MatrixXd d(kModes, 2 * kModes);
  for (Eigen::Index i = 0; i < kModes; ++i)
    for (Eigen::Index c = 0; c < 2 * kModes; ++c)
      d(i, c) = 0.05 * std::cos(2.0 * psi + static_cast<double>(i + 2 * c));
  return d;
}

response::MemoryLinearisation linearisationAt(const std::vector<double>& psi) {
  response::MemoryLinearisation l;
  for (const double a : psi) {
    l.output.push_back(outputAt(a));
    l.decay.push_back(decayAt(a));
    l.input.push_back(inputAt(a));
    l.direct.push_back(directAt(a));
  }
  return l;
}

// The memory change e_i along the points for the changes x_k (2n each) at every point, marched
// to the periodic state of memory_linearisation.hpp: the variables that forget are marched
// around `revolutions` times from zero (the earlier revolutions' share decays geometrically), the
// one that forgets nothing once, from zero at the first point.
std::vector<Eigen::VectorXd> marchedMemory(const response::MemoryLinearisation& l,
                                           const std::vector<Eigen::VectorXd>& x, int revolutions) {
  const std::size_t count = l.count();
  std::vector<Eigen::VectorXd> e(count, Eigen::VectorXd::Zero(kMemory));
  Eigen::VectorXd state = Eigen::VectorXd::Zero(kMemory);
  for (int r = 0; r < revolutions; ++r) {
    for (std::size_t i = 0; i < count; ++i) {
      if (i == 0 && r > 0) {
        state = l.decay[0].cwiseProduct(state) + l.input[count - 1] * x[count - 1];
        state(2) = 0.0;  // forgets nothing: no periodic state, each revolution from zero
      } else if (i > 0) {
        state = l.decay[i].cwiseProduct(state) + l.input[i - 1] * x[i - 1];
      }
      e[i] = state;
    }
  }
  return e;
}

}  // namespace

TEST(MemoryLinearisation, BlocksAreThoseOfTheMarchedPeriodicRecursion) {
  const std::size_t count = 40;
  std::vector<double> psi;
  for (std::size_t k = 0; k < count; ++k)
    psi.push_back(2.0 * std::numbers::pi * (static_cast<double>(k) + 0.5) / count);
  const response::MemoryLinearisation l = linearisationAt(psi);
  l.validate(kModes);
  ASSERT_GT((l.periodicFactor().array() == 0.0).count(), 0);  // the variable that forgets nothing
  for (const std::size_t k : {std::size_t{0}, std::size_t{13}, count - 1}) {
    for (Eigen::Index c = 0; c < 2 * kModes; ++c) {
      std::vector<Eigen::VectorXd> x(count, Eigen::VectorXd::Zero(2 * kModes));
      x[k](c) = 1.0;
      const auto e = marchedMemory(l, x, 400);  // the slow variable's decay is at most 0.95
      for (std::size_t i = 0; i < count; ++i) {
        Eigen::VectorXd expected = l.output[i] * e[i];
        if (i == k)
          expected += l.direct[i] * x[i];
        const Eigen::VectorXd got = l.block(i, k).col(c);
        EXPECT_LT((got - expected).norm(), 1e-12 * std::max(1.0, expected.norm()))
            << "i " << i << " k " << k << " column " << c;
      }
    }
  }
  EXPECT_THROW(l.block(count, 0), std::out_of_range);
  response::MemoryLinearisation broken = l;
  broken.input[3].resize(kMemory, kModes);
  EXPECT_THROW(broken.validate(kModes), std::logic_error);
}

namespace {

// A linear periodic system with the memory of linearisationAt: for the trajectory of the last
// beginIteration, r_i = p'' + C p' + K p - f(psi) + output_i e_i + direct_i x_i with e marched
// as in memory_linearisation.hpp. Its local tangents hold the memory (and the direct term) fixed;
// memoryLinearisation() reports them unless withheld.
class LinearMemorySystem final : public response::ModalSystem {
 public:
  explicit LinearMemorySystem(bool report_memory) : report_memory_(report_memory) {
    mass_ = Eigen::MatrixXd::Identity(kModes, kModes);
    damping_ = Eigen::Vector2d(0.2, 0.3).asDiagonal();
    stiffness_ = Eigen::Vector2d(2.3 * 2.3, 4.7 * 4.7).asDiagonal();
  }
  Eigen::Index size() const override { return kModes; }
  const Eigen::MatrixXd& mass() const override { return mass_; }
  const Eigen::MatrixXd& damping() const override { return damping_; }
  const Eigen::MatrixXd& stiffness() const override { return stiffness_; }

  void beginIteration(const std::vector<response::ModalPoint>& trajectory) override {
    psi_.clear();
    std::vector<Eigen::VectorXd> x;
    for (const response::ModalPoint& p : trajectory) {
      psi_.push_back(p.psi);
      x.push_back(motion(p));
    }
    const response::MemoryLinearisation l = linearisationAt(psi_);
    // Once around from zero, closed periodically by the factor, then around again.
    Eigen::VectorXd state = Eigen::VectorXd::Zero(kMemory);
    const std::size_t count = psi_.size();
    for (std::size_t i = 1; i <= count; ++i)
      state = l.decay[i % count].cwiseProduct(state) + l.input[i - 1] * x[i - 1];
    state = l.periodicFactor().cwiseProduct(state);
    memory_.assign(count, state);
    for (std::size_t i = 1; i < count; ++i) {
      state = l.decay[i].cwiseProduct(state) + l.input[i - 1] * x[i - 1];
      memory_[i] = state;
    }
  }

  response::ModalResidual residual(const response::ModalPoint& point,
                                   bool tangents) const override {
    const std::size_t i = indexOf(point.psi);
    response::ModalResidual out;
    const Eigen::Vector2d forcing(std::cos(point.psi), std::sin(2.0 * point.psi) + 0.4);
    out.r = point.pdd + damping_ * point.pd + stiffness_ * point.p - forcing +
            outputAt(point.psi) * memory_[i] + directAt(point.psi) * motion(point);
    if (tangents) {
      out.dr_dp = stiffness_;
      out.dr_dpd = damping_;
      out.dr_dpdd = mass_;
    }
    return out;
  }

  response::MemoryLinearisation memoryLinearisation(
      const std::vector<response::ModalPoint>& trajectory) const override {
    std::vector<double> psi;
    for (const response::ModalPoint& p : trajectory)
      psi.push_back(p.psi);
    return report_memory_ ? linearisationAt(psi) : response::MemoryLinearisation{};
  }

 private:
  static Eigen::VectorXd motion(const response::ModalPoint& p) {
    Eigen::VectorXd x(2 * kModes);
    x << p.p, p.pd;
    return x;
  }
  std::size_t indexOf(double psi) const {
    const auto at = std::lower_bound(psi_.begin(), psi_.end(), psi - 1e-12);
    if (at == psi_.end() || std::abs(*at - psi) > 1e-12)
      throw std::logic_error("LinearMemorySystem: residual off the trajectory");
    return static_cast<std::size_t>(at - psi_.begin());
  }

  bool report_memory_;
  Eigen::MatrixXd mass_, damping_, stiffness_;
  std::vector<double> psi_;
  std::vector<Eigen::VectorXd> memory_;
};

response::PeriodicSolution solveLinear(bool report_memory) {
  response::FetOptions options;
  options.elements = 8;
  options.tolerance = 1e-11;
  options.residual_tolerance = 1e-10;
  LinearMemorySystem system(report_memory);
  return response::FetSolver(options).solve(system, nullptr);
}

}  // namespace

TEST(MemoryLinearisation, TheFetSweepMakesALinearSystemConvergeInOneCorrection) {
  const auto exact = solveLinear(true);
  ASSERT_TRUE(exact.report().converged) << exact.report().summary();
  EXPECT_EQ(exact.report().iterations, 1) << exact.report().summary();
  // The memory is not negligible: without its tangents Newton needs more corrections.
  const auto lagged = solveLinear(false);
  ASSERT_TRUE(lagged.report().converged) << lagged.report().summary();
  EXPECT_GT(lagged.report().iterations, 2) << lagged.report().summary();
  EXPECT_LT((lagged.nodalValues() - exact.nodalValues()).cwiseAbs().maxCoeff(),
            1e-9 * exact.nodalValues().cwiseAbs().maxCoeff());
}
