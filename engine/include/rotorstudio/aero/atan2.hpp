#pragma once
// atan2(y, x) for the sections' inflow angle (section_flow.cpp), which the memory march and every
// airload evaluation ask for at each station: libm's took 5 % of an evaluation. Within 2 ulp of
// std::atan2 for finite arguments (tests/engine/test_atan2.cpp); zeros, infinities and NaN are
// passed to std::atan2.
// The ratio t = min(|x|, |y|) / max(|x|, |y|) in [0, 1]; above tan(pi/12) = 0.268 it is reduced
// by atan t = atan c + atan((t - c) / (1 + c t)) about c = 1/2 (t up to 0.7) or c = 1 (t - c exact,
// both constants exact), which leaves |t| <= 0.268, where atan t = t sum_(n=0..13) (-t^2)^n /
// (2n + 1) (truncation below 4e-18 relative); then pi/2 - a where |y| > |x|, pi - a where x < 0,
// and the sign of y. atan(1/2), pi/4, pi/2 and pi enter as two doubles (rounding below 1e-32).
#include <array>
#include <cmath>

namespace rotorstudio::aero::detail {

// c[n] = (-1)^n / (2n + 1) for n = 0 .. 13.
inline constexpr std::array<double, 14> kAtanSeries = [] {
  std::array<double, 14> c{};
  for (std::size_t n = 0; n < c.size(); ++n)
    c[n] = (n % 2 == 0 ? 1.0 : -1.0) / static_cast<double>(2 * n + 1);
  return c;
}();

inline double fastAtan2(double y, double x) {
  if (!(std::isfinite(x) && std::isfinite(y)) || (x == 0.0 && y == 0.0))
    return std::atan2(y, x);
  const double ax = std::abs(x), ay = std::abs(y);
  constexpr double kReduceAbove = 0.2679491924311227, kCentreSwitch = 0.7;
  constexpr double kAtanHalfHi = 0.4636476090008061, kAtanHalfLo = 2.2698777452961687e-17;
  constexpr double kPi4Hi = 0.7853981633974483, kPi4Lo = 3.061616997868383e-17;
  constexpr double kPi2Hi = 1.5707963267948966, kPi2Lo = 6.123233995736766e-17;
  constexpr double kPiHi = 3.141592653589793, kPiLo = 1.2246467991473532e-16;
  double t = std::min(ax, ay) / std::max(ax, ay);
  double offset_hi = 0.0, offset_lo = 0.0;
  if (t > kReduceAbove) {
    const bool half = t <= kCentreSwitch;
    const double centre = half ? 0.5 : 1.0;
    t = (t - centre) / std::fma(centre, t, 1.0);
    offset_hi = half ? kAtanHalfHi : kPi4Hi;
    offset_lo = half ? kAtanHalfLo : kPi4Lo;
  }
  // t + t u sum_(n=1..13) c[n] u^(n-1), u = t^2, the sum by Estrin's scheme (as lag_step.hpp's
  // polynomial14): the leading t exact, the rest's rounding scaled by u <= 0.072.
  const auto& c = kAtanSeries;
  const double u = t * t, u2 = u * u, u4 = u2 * u2, u8 = u4 * u4;
  const auto pair = [&](std::size_t n) { return c[n] + c[n + 1] * u; };
  const double q0 = pair(1) + pair(3) * u2, q1 = pair(5) + pair(7) * u2;
  const double q2 = pair(9) + pair(11) * u2, q3 = c[13];
  const double a_rest = (t * u) * ((q0 + q1 * u4) + (q2 + q3 * u4) * u8);
  double a = t + a_rest;
  a = offset_hi + (a + offset_lo);
  if (ay > ax)
    a = kPi2Hi - (a - kPi2Lo);
  if (x < 0.0)
    a = kPiHi - (a - kPiLo);
  return std::copysign(a, y);
}

}  // namespace rotorstudio::aero::detail
