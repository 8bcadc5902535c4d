// docs/validation.md item 8: the indicial (Leishman-Beddoes) attached-flow lift.
//
// What is compared with Theodorsen: the model is driven by a plunge-equivalent harmonic angle of
// attack alpha(s) = alpha0 sin(k s) with zero pitch rate, so the three-quarter-chord angle equals
// alpha. Theodorsen's circulatory lift is then 2 pi C(k) alpha, and the model's is
// c_n,alpha alpha_e: the complex ratio alpha_e / alpha over a periodic cycle is the model's C(k).
// (Kirchhoff separation is not involved: alpha_e itself is compared.)
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstddef>
#include <iostream>
#include <numbers>

#include "rotorstudio/aero/indicial_model.hpp"
#include "rotorstudio/aero/kirchhoff.hpp"

namespace {

namespace aero = rotorstudio::aero;
using std::numbers::pi;

constexpr double kDeg = pi / 180.0;

// Theodorsen's function from Bessel functions: C = H1(k) / (H1(k) + i H0(k)), H = J - i Y.
std::complex<double> theodorsen(double k) {
  const std::complex<double> h0(std::cyl_bessel_j(0.0, k), -std::cyl_neumann(0.0, k));
  const std::complex<double> h1(std::cyl_bessel_j(1.0, k), -std::cyl_neumann(1.0, k));
  return h1 / (h1 + std::complex<double>(0.0, 1.0) * h0);
}

struct Harmonic {
  std::complex<double> alpha_e;      // first harmonic of alpha_e, complex amplitude (sin -> 1)
  std::complex<double> cn;           // first harmonic of the total c_n
  double max_error_vs_static = 0.0;  // max |c_n - c_n,static| over the last cycle / amplitude
};

// Drives the model with alpha = alpha0 sin(k s) (and pitch rate alpha' if pitching) for `cycles`
// periods, then projects the last period onto sin and cos (complex amplitude: a + i b for
// a sin + b cos, so a lag is a negative phase).
Harmonic drive(const aero::IndicialModel& model, double k, double alpha0, double mach,
               bool pitching, int cycles) {
  constexpr std::size_t kStepsPerCycle = 4000;
  const double ds = 2.0 * pi / k / static_cast<double>(kStepsPerCycle);
  const auto inputAt = [&](double s) {
    aero::IndicialInput in;
    in.alpha = alpha0 * std::sin(k * s);
    in.pitch_rate = pitching ? alpha0 * k * std::cos(k * s) : 0.0;
    in.mach = mach;
    return in;
  };
  aero::IndicialState state = model.steadyState(inputAt(0.0));
  Harmonic h;
  const double static_slope = model.airfoil().lift_slope / std::sqrt(1.0 - mach * mach);
  const std::size_t total = static_cast<std::size_t>(cycles) * kStepsPerCycle;
  for (std::size_t n = 1; n <= total; ++n) {
    const double s = static_cast<double>(n) * ds;
    const aero::IndicialInput in = inputAt(s);
    const aero::UnsteadyCoefficients c = model.advance(state, in, ds);
    if (n > total - kStepsPerCycle) {
      const std::complex<double> basis(std::sin(k * s), std::cos(k * s));
      const double w = 2.0 / static_cast<double>(kStepsPerCycle);
      h.alpha_e += w * c.alpha_effective * basis;
      const double cn_static =
          static_slope * in.alpha *
          aero::kirchhoffFactor(aero::separationPoint(in.alpha, model.airfoil()));
      h.max_error_vs_static = std::max(h.max_error_vs_static, std::abs(c.section.cl - cn_static));
    }
  }
  h.max_error_vs_static /= static_slope * alpha0;
  h.alpha_e /= alpha0;
  return h;
}

struct TheodorsenCase {
  double k, magnitude, phase_deg;
};

TEST(Theodorsen, PublishedValuesMatchBesselFunctions) {
  for (const TheodorsenCase c : {TheodorsenCase{0.1, 0.8496, -11.70}, {0.3, 0.6887, -15.09}}) {
    const std::complex<double> exact = theodorsen(c.k);
    EXPECT_NEAR(std::abs(exact), c.magnitude, 5e-5);
    EXPECT_NEAR(std::arg(exact) / kDeg, c.phase_deg, 5e-3);
  }
}

TEST(Theodorsen, JonesWagnerFitReproducesTheodorsenFunction) {
  const aero::IndicialModel model(aero::Airfoil{}, aero::IndicialOptions::jonesWagner());
  for (const TheodorsenCase c : {TheodorsenCase{0.1, 0.8496, -11.70}, {0.3, 0.6887, -15.09}}) {
    const Harmonic h = drive(model, c.k, 1.0 * kDeg, 0.0, false, 12);
    const double magnitude_error = std::abs(h.alpha_e) / c.magnitude - 1.0;
    const double phase_error = std::arg(h.alpha_e) / kDeg - c.phase_deg;
    std::cout << "k = " << c.k << ": |C| = " << std::abs(h.alpha_e) << " ("
              << 100.0 * magnitude_error << " %), phase = " << std::arg(h.alpha_e) / kDeg
              << " deg (" << phase_error << " deg)\n";
    EXPECT_LT(std::abs(magnitude_error), 0.02) << "k = " << c.k;
    EXPECT_LT(std::abs(phase_error), 1.5) << "k = " << c.k;
    // The model is a two-pole fit: it should equal the fit's own transfer function
    // 1 - sum A_i i k / (i k + b_i) to discretisation accuracy.
    const std::complex<double> ik(0.0, c.k);
    const std::complex<double> fit = 1.0 - 0.165 * ik / (ik + 0.0455) - 0.335 * ik / (ik + 0.3);
    EXPECT_LT(std::abs(h.alpha_e - fit), 1e-4) << "k = " << c.k;
  }
}

TEST(IndicialLift, BeddoesStepResponseIsExact) {
  const aero::IndicialOptions o = aero::IndicialOptions::beddoes();
  const aero::IndicialModel model(aero::Airfoil{}, o);
  for (const double mach : {0.3, 0.6}) {
    const double beta2 = 1.0 - mach * mach;
    const double alpha0 = 2.0 * kDeg;
    aero::IndicialState state = model.steadyState({0.0, 0.0, mach});
    model.advance(state, {alpha0, 0.0, mach}, 0.0);  // the step, at s = 0
    double s = 0.0;
    for (const double target : {0.0, 1.0, 5.0, 10.0, 20.0, 50.0}) {
      while (s < target - 1e-12) {
        model.advance(state, {alpha0, 0.0, mach}, 0.25);
        s += 0.25;
      }
      const double expected =
          1.0 - o.a1 * std::exp(-o.b1 * beta2 * s) - o.a2 * std::exp(-o.b2 * beta2 * s);
      const aero::UnsteadyCoefficients c = model.coefficients(state);
      EXPECT_NEAR(c.alpha_effective / alpha0, expected, 1e-10) << "M " << mach << " s " << s;
      // The impulsive load starts at the piston-theory value 4 alpha / M and decays with
      // T_alpha = 2 M K_alpha, K_alpha = 0.75 / ((1 - M) + pi beta^2 M^2 (A1 b1 + A2 b2)).
      const double k_alpha =
          0.75 / ((1.0 - mach) + pi * beta2 * mach * mach * (o.a1 * o.b1 + o.a2 * o.b2));
      EXPECT_NEAR(c.cn_noncirculatory, 4.0 * alpha0 / mach * std::exp(-s / (2.0 * mach * k_alpha)),
                  1e-10)
          << "M " << mach << " s " << s;
    }
  }
}

// As k -> 0 the circulatory plus non-circulatory lift of a pitching section tends to the
// quasi-steady (static) value c_n,alpha alpha ((1 + sqrt f(alpha))/2)^2; the deviation is first
// order in k.
TEST(IndicialLift, BeddoesLiftApproachesQuasiSteadyAsFrequencyVanishes) {
  const aero::IndicialModel model(aero::Airfoil{}, aero::IndicialOptions::beddoes());
  double previous = 1.0;
  for (const double k : {0.04, 0.02, 0.01, 0.005}) {
    const Harmonic h = drive(model, k, 3.0 * kDeg, 0.3, true, 3);
    EXPECT_LT(h.max_error_vs_static, 0.8 * previous) << "k = " << k;
    previous = h.max_error_vs_static;
  }
  EXPECT_LT(previous, 0.03);
}

}  // namespace
