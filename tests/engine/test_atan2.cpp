// fastAtan2 (atan2.hpp) against std::atan2: within 2 ulp of libm's over every quadrant and a
// wide range of ratios and magnitudes, exact at the special values.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "rotorstudio/aero/atan2.hpp"

namespace {

using rotorstudio::aero::detail::fastAtan2;

// |a - b| in units of the last place of b.
double ulps(double a, double b) {
  const double spacing =
      std::nextafter(std::abs(b), std::numeric_limits<double>::infinity()) - std::abs(b);
  return std::abs(a - b) / spacing;
}

TEST(FastAtan2, WithinTwoUlpOfLibm) {
  std::mt19937_64 random(20261222);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), exponent(-30.0, 30.0);
  double worst = 0.0;
  for (int i = 0; i < 2000000; ++i) {
    // Magnitudes over 1e-30 .. 1e30 for half the pairs, of order one (the flows) for the rest.
    const double scale = i % 2 == 0 ? std::pow(10.0, exponent(random)) : 1.0;
    const double y = unit(random) * (i % 4 < 2 ? scale : 1.0), x = unit(random);
    worst = std::max(worst, ulps(fastAtan2(y, x), std::atan2(y, x)));
  }
  // Ratios near the reduction's switch tan(pi/12), near 1 and near 0, in all quadrants.
  for (const double t : {0.2679491924311227, 0.26794919243112, 0.267949192431123, 1.0, 0.9999999999,
                         1e-300, 0.5773502691896258}) {
    for (const double sx : {1.0, -1.0}) {
      for (const double sy : {1.0, -1.0}) {
        worst = std::max(worst, ulps(fastAtan2(sy * t, sx), std::atan2(sy * t, sx)));
        worst = std::max(worst, ulps(fastAtan2(sy, sx * t), std::atan2(sy, sx * t)));
      }
    }
  }
  EXPECT_LE(worst, 2.0);
}

TEST(FastAtan2, SpecialValuesAsLibm) {
  const double inf = std::numeric_limits<double>::infinity();
  for (const double y : {0.0, -0.0, 1.0, -1.0, inf, -inf}) {
    for (const double x : {0.0, -0.0, 2.0, -2.0, inf, -inf}) {
      const double a = fastAtan2(y, x), b = std::atan2(y, x);
      EXPECT_EQ(a, b) << y << ", " << x;
      EXPECT_EQ(std::signbit(a), std::signbit(b)) << y << ", " << x;
    }
  }
  EXPECT_TRUE(std::isnan(fastAtan2(std::nan(""), 1.0)));
  EXPECT_TRUE(std::isnan(fastAtan2(1.0, std::nan(""))));
  EXPECT_EQ(fastAtan2(1.0, 1.0), std::numbers::pi / 4);
}

}  // namespace
