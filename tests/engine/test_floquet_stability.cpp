// Floquet stability of a periodic response (response/floquet_stability.hpp; docs/validation.md
// item 26) against exact and published results: a damped oscillator's multipliers, and the
// first instability tongue of Mathieu's equation.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <functional>
#include <numbers>

#include "rotorstudio/input_error.hpp"
#include "rotorstudio/response/floquet_stability.hpp"

using namespace rotorstudio;
using namespace rotorstudio::response;

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// x'' + c x' + k(psi) x = 0 in one coordinate: a linear system whose periodic solution is rest.
class ScalarSystem final : public ModalSystem {
 public:
  ScalarSystem(double c, std::function<double(double)> k, double k_nominal)
      : c_(c), k_(std::move(k)) {
    mass_ = Eigen::MatrixXd::Identity(1, 1);
    damping_ = Eigen::MatrixXd::Constant(1, 1, c);
    stiffness_ = Eigen::MatrixXd::Constant(1, 1, k_nominal);
  }
  Eigen::Index size() const override { return 1; }
  const Eigen::MatrixXd& mass() const override { return mass_; }
  const Eigen::MatrixXd& damping() const override { return damping_; }
  const Eigen::MatrixXd& stiffness() const override { return stiffness_; }
  ModalResidual residual(const ModalPoint& point, bool tangents) const override {
    ModalResidual r;
    const double k = k_(point.psi);
    r.r = point.pdd + c_ * point.pd + k * point.p;
    if (tangents) {
      r.dr_dp = Eigen::MatrixXd::Constant(1, 1, k);
      r.dr_dpd = damping_;
      r.dr_dpdd = mass_;
    }
    return r;
  }

 private:
  double c_;
  std::function<double(double)> k_;
  Eigen::MatrixXd mass_, damping_, stiffness_;
};

class Rest final : public PeriodicResponse {
 public:
  Eigen::Index size() const override { return 1; }
  ModalPoint at(double psi) const override {
    return {wrapAzimuth(psi), Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1),
            Eigen::VectorXd::Zero(1)};
  }
};

// Mathieu's equation x'' + (delta + epsilon cos psi) x = 0.
FloquetResult mathieu(double delta, double epsilon) {
  const ScalarSystem system(
      0.0, [=](double psi) { return delta + epsilon * std::cos(psi); }, delta);
  return floquetStability(system, Rest{});
}

// Steps fine enough that Runge-Kutta's phase error, (w h)^4 / 120 of the phase turned, stays
// near 1e-11 at 1.3 /rev and 1e-9 at 6.26 /rev.
constexpr FloquetOptions kFine{.steps = 2000};

}  // namespace

// x'' + 2 zeta w x' + w^2 x = 0: z = exp(2 pi (-zeta w +- i w sqrt(1 - zeta^2))) exactly.
TEST(FloquetStability, ADampedOscillatorHasItsExactMultipliers) {
  const double w = 1.3, zeta = 0.05;
  const ScalarSystem system(
      2.0 * zeta * w, [=](double) { return w * w; }, w * w);
  const FloquetResult f = floquetStability(system, Rest{}, kFine);
  ASSERT_EQ(f.modes.size(), 1u);  // one complex pair
  const FloquetMode& m = f.modes[0];
  const double wd = w * std::sqrt(1.0 - zeta * zeta);
  const std::complex<double> exact = std::exp(kTwoPi * std::complex<double>(-zeta * w, wd));
  EXPECT_NEAR(std::abs(m.multiplier - exact), 0.0, 1e-8);
  EXPECT_NEAR(m.decay_rate, -zeta * w, 1e-8);
  EXPECT_NEAR(m.frequency, wd, 1e-8);  // 1.297 /rev: shifted to the whole /rev nearest w
  EXPECT_NEAR(m.damping_ratio, zeta, 1e-8);
  EXPECT_NEAR(f.largest_multiplier, std::exp(-kTwoPi * zeta * w), 1e-8);
  EXPECT_EQ(f.verdict(), StabilityVerdict::Stable);
  EXPECT_EQ(m.dominant_mode, 0);
}

// A frequency just below a whole /rev (0.8 /rev) is found as 0.8, not 1.2 or -0.2.
TEST(FloquetStability, AFrequencyIsPlacedNearestTheModesNaturalFrequency) {
  for (const double w : {0.8, 2.2, 6.26}) {
    const ScalarSystem system(
        0.01, [=](double) { return w * w; }, w * w);
    const FloquetResult f = floquetStability(system, Rest{}, kFine);
    ASSERT_EQ(f.modes.size(), 1u);
    EXPECT_NEAR(f.modes[0].frequency, std::sqrt(w * w - 0.25e-4), 1e-8) << w;
  }
}

// Mathieu's first tongue, where the response doubles its period (a multiplier through -1): the
// transition curves delta = 1/4 +- epsilon / 2 - epsilon^2 / 8 + O(epsilon^3) (Nayfeh & Mook
// 1979, Nonlinear Oscillations, section 5.4; Rand 2012, Lecture Notes on Nonlinear Vibrations,
// ch. 4). Between them the response grows, outside it stays bounded (|z| = 1: no damping).
TEST(FloquetStability, MathieusFirstTongueLiesBetweenItsTransitionCurves) {
  const double epsilon = 0.1;
  const FloquetResult inside = mathieu(0.25, epsilon);
  EXPECT_EQ(inside.verdict(), StabilityVerdict::Unstable);
  EXPECT_GT(inside.largest_multiplier, 1.1);
  // The growing multiplier is real and negative: period doubling.
  EXPECT_LT(inside.modes.front().multiplier.real(), -1.0);
  EXPECT_NEAR(inside.modes.front().multiplier.imag(), 0.0, 1e-9);
  for (const double delta : {0.15, 0.35})
    EXPECT_NEAR(mathieu(delta, epsilon).largest_multiplier, 1.0, 1e-7) << delta;

  // Each transition curve by bisection on the growth rate.
  const auto unstable = [&](double delta) {
    return mathieu(delta, epsilon).modes.front().decay_rate > 1e-6;
  };
  const auto boundary = [&](double stable_delta, double unstable_delta) {
    for (int i = 0; i < 30; ++i) {
      const double mid = 0.5 * (stable_delta + unstable_delta);
      (unstable(mid) ? unstable_delta : stable_delta) = mid;
    }
    return 0.5 * (stable_delta + unstable_delta);
  };
  const double second_order = -epsilon * epsilon / 8.0;
  EXPECT_NEAR(boundary(0.15, 0.25), 0.25 - epsilon / 2.0 + second_order, 1e-4);
  EXPECT_NEAR(boundary(0.35, 0.25), 0.25 + epsilon / 2.0 + second_order, 1e-4);
}

TEST(FloquetStability, RefusesTooFewSteps) {
  const ScalarSystem system(
      0.0, [](double) { return 1.0; }, 1.0);
  EXPECT_THROW(floquetStability(system, Rest{}, {.steps = 4}), InputError);
  EXPECT_THROW(floquetStability(system, Rest{}, {.max_step_phase = 0.0}), InputError);
}
