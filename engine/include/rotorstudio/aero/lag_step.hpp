#pragma once
// A first-order lag over a step of z >= 0 time constants: the decay exp(-z) and the weight of a
// ramp input, (1 - exp(-z)) / z (1 at z = 0), as the exact recursions of the indicial model use
// them (Leishman 2006, ch. 8, the ramp-invariant form). The memory march takes five per station
// and sub-step (four memory variables and the separation lag), so they are computed here without
// libm's expm1 (a third of the march's time):
// - z < 0.25: the ramp weight's Taylor series sum_n (-z)^n / (n + 1)! to n = 13 (error below
//   1e-17), and the decay 1 - z ramp;
// - above: exp(-z) by range reduction, exp(-z) = 2^k exp(r) with |r| <= ln 2 / 2, and the
//   degree-13 Taylor polynomial of exp(r) (truncation below 1e-17 relative); the ramp weight
//   (1 - decay) / z then loses at most 1 / z ulp to cancellation.
// Both agree with std::expm1 to a few units in the last place (tests/engine/test_lag_step.cpp).
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>

namespace rotorstudio::aero::detail {

struct LagStep {
  double decay, ramp;
};

// c[n] = 1 / n! for n = 0 .. 14.
inline constexpr std::array<double, 15> kInverseFactorials = [] {
  std::array<double, 15> c{};
  c[0] = 1.0;
  for (std::size_t n = 1; n < c.size(); ++n)
    c[n] = c[n - 1] / static_cast<double>(n);
  return c;
}();

inline LagStep lagStep(double z) {
  constexpr double kSeriesEnd = 0.25;
  // Beyond this exp(-z) is about the smallest normal double (2^-1022) and the scale 2^k would
  // not be a normal double: the decay is then taken as 0.
  constexpr double kUnderflow = 708.7;
  if (!(z >= 0.0))  // a negative or NaN step is no lag: NaN, as std::expm1 of NaN
    return {std::nan(""), std::nan("")};
  if (z < kSeriesEnd) {
    double ramp = kInverseFactorials[14];
    for (int n = 13; n >= 1; --n)  // sum_(n=0..13) (-z)^n / (n + 1)!
      ramp = kInverseFactorials[static_cast<std::size_t>(n)] - z * ramp;
    return {1.0 - z * ramp, ramp};
  }
  if (z > kUnderflow)
    return {0.0, 1.0 / z};
  constexpr double kLog2e = 1.4426950408889634;
  constexpr double kLn2Hi = 6.93147180369123816490e-01;  // ln 2 = hi + lo, k hi exact
  constexpr double kLn2Lo = 1.90821492927058770002e-10;
  const double k = std::nearbyint(-z * kLog2e);
  const double r = (-z - k * kLn2Hi) - k * kLn2Lo;
  double p = kInverseFactorials[13];
  for (int n = 12; n >= 0; --n)  // sum_(n=0..13) r^n / n!
    p = kInverseFactorials[static_cast<std::size_t>(n)] + r * p;
  const auto biased = static_cast<std::uint64_t>(static_cast<std::int64_t>(k) + 1023);
  const double decay = p * std::bit_cast<double>(biased << 52);
  return {decay, (1.0 - decay) / z};
}

}  // namespace rotorstudio::aero::detail
