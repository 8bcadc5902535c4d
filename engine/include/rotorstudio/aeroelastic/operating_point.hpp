#pragma once
// OperatingPoint: what the trim iterates on and the response solver holds fixed: the blade
// pitch controls and the shaft attitude. theta(psi) = theta0 + theta1c cos psi + theta1s sin psi
// (+ pretwist); angles in radians.
#include <cmath>

namespace rotorstudio::aeroelastic {

struct OperatingPoint {
  double theta0 = 0.0;
  double theta1c = 0.0;
  double theta1s = 0.0;
  double shaft_tilt = 0.0;  // alpha_s, forward positive
  double shaft_roll = 0.0;  // phi_s, to starboard positive

  double pitch(double psi) const {
    return theta0 + theta1c * std::cos(psi) + theta1s * std::sin(psi);
  }
  double pitchRate(double psi) const { return -theta1c * std::sin(psi) + theta1s * std::cos(psi); }
  double pitchAccel(double psi) const { return -theta1c * std::cos(psi) - theta1s * std::sin(psi); }
};

// What every blade station shares at one azimuth: its sine and cosine and the collective and
// cyclic pitch there with its rate (pretwist and elastic twist excluded), computed once for all
// the stations instead of once per station.
struct Azimuth {
  Azimuth(double azimuth, const OperatingPoint& op)
      : psi(azimuth),
        cos_psi(std::cos(azimuth)),
        sin_psi(std::sin(azimuth)),
        pitch(op.theta0 + op.theta1c * cos_psi + op.theta1s * sin_psi),
        pitch_rate(-op.theta1c * sin_psi + op.theta1s * cos_psi) {}
  double psi, cos_psi, sin_psi, pitch, pitch_rate;
};

}  // namespace rotorstudio::aeroelastic
