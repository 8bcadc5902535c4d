#pragma once
// A first-order lag over a step of z >= 0 time constants: the decay exp(-z) and the weight of a
// ramp input, (1 - exp(-z)) / z (1 at z = 0), as the exact recursions of the indicial model use
// them (Leishman 2006, ch. 8, the ramp-invariant form). The memory march takes five per station
// and sub-step (four memory variables and the separation lag), so they are computed here without
// libm's expm1 (a third of the march's time):
// - z < 0.5: the ramp weight's Taylor series sum_n (-z)^n / (n + 1)! to n = 13 (truncation
//   below 6e-17 relative), and the decay 1 - z ramp;
// - above: exp(-z) by range reduction, exp(-z) = 2^k exp(r) with |r| <= ln 2 / 2, and the
//   degree-13 Taylor polynomial of exp(r) (truncation below 1e-17 relative); the ramp weight
//   (1 - decay) / z then loses at most 1 / z ulp (2 ulp) to cancellation.
// Both polynomials by Estrin's scheme (polynomial14). Both agree with std::expm1 to a few units in
// the last place (tests/engine/test_lag_step.cpp).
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

// sum_(n=0..13) c[first + n] x^n by Estrin's scheme (pairs, then pairs of pairs in x^2, x^4, x^8):
// the same polynomial as Horner's rule with a dependency chain of 4 multiply-adds instead of 13,
// which is what a march of many independent lags waits on.
inline double polynomial14(std::size_t first, double x) {
  const auto& c = kInverseFactorials;
  const double x2 = x * x, x4 = x2 * x2, x8 = x4 * x4;
  const auto pair = [&](std::size_t n) { return c[first + n] + c[first + n + 1] * x; };
  const double q0 = pair(0) + pair(2) * x2, q1 = pair(4) + pair(6) * x2;
  const double q2 = pair(8) + pair(10) * x2, q3 = pair(12);
  return (q0 + q1 * x4) + (q2 + q3 * x4) * x8;
}

inline LagStep lagStep(double z) {
  constexpr double kSeriesEnd = 0.5;
  // Beyond this exp(-z) is about the smallest normal double (2^-1022) and the scale 2^k would
  // not be a normal double: the decay is then taken as 0.
  constexpr double kUnderflow = 708.7;
  if (!(z >= 0.0))  // a negative or NaN step is no lag: NaN, as std::expm1 of NaN
    return {std::nan(""), std::nan("")};
  if (z < kSeriesEnd) {
    const double ramp = polynomial14(1, -z);  // sum_(n=0..13) (-z)^n / (n + 1)!
    return {1.0 - z * ramp, ramp};
  }
  if (z > kUnderflow)
    return {0.0, 1.0 / z};
  constexpr double kLog2e = 1.4426950408889634;
  constexpr double kLn2Hi = 6.93147180369123816490e-01;  // ln 2 = hi + lo, k hi exact
  constexpr double kLn2Lo = 1.90821492927058770002e-10;
  const double k = std::nearbyint(-z * kLog2e);
  const double r = (-z - k * kLn2Hi) - k * kLn2Lo;
  const double p = polynomial14(0, r);  // sum_(n=0..13) r^n / n!
  const auto biased = static_cast<std::uint64_t>(static_cast<std::int64_t>(k) + 1023);
  const double decay = p * std::bit_cast<double>(biased << 52);
  return {decay, (1.0 - decay) / z};
}

}  // namespace rotorstudio::aero::detail
