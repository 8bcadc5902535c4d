#include "rotorstudio/aero/section_flow.hpp"

#include <cmath>
#include <numbers>

#include "rotorstudio/aero/atan2.hpp"

namespace rotorstudio::aero {
namespace {

constexpr double kPi = std::numbers::pi;

// Wraps an angle to (-pi, pi].
double wrapAngle(double angle) {
  if (angle > -kPi && angle <= kPi)
    return angle;  // the usual case; what remainder would return
  const double wrapped = std::remainder(angle, 2.0 * kPi);  // in [-pi, pi]
  return wrapped <= -kPi ? wrapped + 2.0 * kPi : wrapped;
}

}  // namespace

FlowAngles flowAngles(const SectionFlow& flow) {
  FlowAngles angles;
  // Not std::hypot: the velocities are of order one (no overflow to guard against), and hypot's
  // exact rounding cost 2 % of an evaluation.
  angles.speed = std::sqrt(flow.u_t * flow.u_t + flow.u_p * flow.u_p);
  angles.inflow_angle = detail::fastAtan2(flow.u_p, flow.u_t);  // libm's within 2 ulp
  angles.alpha = wrapAngle(flow.theta - angles.inflow_angle);
  angles.reversed = std::abs(angles.alpha) > 0.5 * kPi;
  angles.airfoil_alpha =
      angles.reversed ? angles.alpha - std::copysign(kPi, angles.alpha) : angles.alpha;
  return angles;
}

}  // namespace rotorstudio::aero
