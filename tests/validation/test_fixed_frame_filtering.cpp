// docs/validation.md item 23: identical blades filter the rotating root loads. A single rotating
// harmonic n survives in Fz, Mz only for n = p Nb (amplitude Nb A), and in Fx, Fy, Mx, My only
// for n = p Nb +- 1 (amplitude Nb A / 2); everything else vanishes to round-off.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "rotorstudio/loads/fixed_frame.hpp"
#include "rotorstudio/loads/harmonics.hpp"
#include "rotorstudio/loads/vibratory_loads.hpp"

using namespace rotorstudio::loads;

namespace {

constexpr int kBlades = 4;
constexpr int kSamples = 72;

// Rotating loads whose every component is A cos(n psi + phase_c), phases differing per channel.
std::vector<LoadVector> rotatingHarmonic(int n, double amplitude) {
  std::vector<LoadVector> out(kSamples);
  for (int i = 0; i < kSamples; ++i) {
    const double psi = 2.0 * std::numbers::pi * i / kSamples;
    for (std::size_t c = 0; c < 6; ++c)
      out[static_cast<std::size_t>(i)][c] =
          amplitude * std::cos(n * psi + 0.3 * static_cast<double>(c));
  }
  return out;
}

// Largest fixed-frame harmonic amplitude of a component, and at which harmonic.
std::pair<int, double> dominant(const std::vector<double>& x) {
  std::pair<int, double> best{0, std::abs(mean(x))};
  for (int h = 1; 2 * h < kSamples; ++h) {
    const double a = harmonic(x, h).amplitude();
    if (a > best.second)
      best = {h, a};
  }
  return best;
}

double totalOtherThan(const std::vector<double>& x, int keep) {
  double sum = keep == 0 ? 0.0 : std::abs(mean(x));
  for (int h = 1; 2 * h < kSamples; ++h) {
    if (h != keep)
      sum += harmonic(x, h).amplitude();
  }
  return sum;
}

}  // namespace

TEST(FixedFrameFiltering, OnlyMultiplesOfBladeCountSurviveInVerticalForceAndYaw) {
  const double A = 2.5;
  for (int n = 0; n <= 13; ++n) {
    const auto fixed = fixedFrameLoads(rotatingHarmonic(n, A), kBlades);
    for (const std::size_t c : {kFz, kMz}) {
      const auto signal = component(fixed, c);
      if (n % kBlades == 0) {
        const auto [h, a] = dominant(signal);
        EXPECT_EQ(h, n) << "n = " << n;
        const double phase = 0.3 * static_cast<double>(c);
        const double expected = kBlades * A * (n == 0 ? std::abs(std::cos(phase)) : 1.0);
        EXPECT_NEAR(a, expected, 1e-12 * kBlades * A) << "n = " << n;
        EXPECT_LT(totalOtherThan(signal, n), 1e-12 * A) << "n = " << n;
      } else {
        EXPECT_LT(totalOtherThan(signal, -1), 1e-12 * A) << "n = " << n << " component " << c;
      }
    }
  }
}

TEST(FixedFrameFiltering, OnlyNeighboursOfBladeMultiplesSurviveInplane) {
  const double A = 1.5;
  for (int n = 0; n <= 13; ++n) {
    const auto fixed = fixedFrameLoads(rotatingHarmonic(n, A), kBlades);
    const bool survives = (n - 1) % kBlades == 0 || (n + 1) % kBlades == 0;
    const int expected = (n - 1) % kBlades == 0 ? n - 1 : n + 1;
    for (const std::size_t c : {kFx, kFy, kMx, kMy}) {
      const auto signal = component(fixed, c);
      if (survives) {
        EXPECT_EQ(dominant(signal).first, expected) << "n = " << n;
        EXPECT_LT(totalOtherThan(signal, expected), 1e-12 * A) << "n = " << n;
      } else {
        EXPECT_LT(totalOtherThan(signal, -1), 1e-12 * A) << "n = " << n << " component " << c;
      }
    }
  }
}

TEST(FixedFrameFiltering, InplaneChannelsCarryHalfBladeCountFactor) {
  // f_r = cos(n psi) alone: F_x = (Nb/2) cos(4 psi), F_y = +-(Nb/2) sin(4 psi) for n = 3, 5;
  // f_t = cos(n psi) alone: F_x = -+(Nb/2) sin(4 psi), F_y = (Nb/2) cos(4 psi). Moments alike.
  for (const int n : {3, 5}) {
    const double sign = n == 3 ? 1.0 : -1.0;
    for (const std::size_t base : {kFx, kMx}) {
      for (const std::size_t channel : {base, base + 1}) {
        std::vector<LoadVector> rotating(kSamples, LoadVector{});
        for (int i = 0; i < kSamples; ++i) {
          rotating[static_cast<std::size_t>(i)][channel] =
              std::cos(n * 2.0 * std::numbers::pi * i / kSamples);
        }
        const auto fixed = fixedFrameLoads(rotating, kBlades);
        const auto x = harmonic(component(fixed, base), 4);
        const auto y = harmonic(component(fixed, base + 1), 4);
        const bool radial = channel == base;
        EXPECT_NEAR(x.cos, radial ? 2.0 : 0.0, 1e-12);
        EXPECT_NEAR(x.sin, radial ? 0.0 : -2.0 * sign, 1e-12);
        EXPECT_NEAR(y.cos, radial ? 0.0 : 2.0, 1e-12);
        EXPECT_NEAR(y.sin, radial ? 2.0 * sign : 0.0, 1e-12);
      }
    }
  }
  EXPECT_THROW(fixedFrameLoads(std::vector<LoadVector>(70), kBlades), std::invalid_argument);
}
