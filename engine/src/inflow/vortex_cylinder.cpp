#include "rotorstudio/inflow/vortex_cylinder.hpp"

#include <cmath>
#include <numbers>

namespace rotorstudio::inflow {

Eigen::Vector3d cylinderVelocity(const VortexCylinder& cylinder, const Eigen::Vector3d& point) {
  using std::numbers::pi;
  const double a = cylinder.radius, eps2 = cylinder.smoothing * cylinder.smoothing;
  const Eigen::Vector3d offset = point - cylinder.start;
  const double s = offset.dot(cylinder.axis);
  const Eigen::Vector3d radial = offset - s * cylinder.axis;
  const double r = radial.norm();
  if (r < 1e-9 * a) {  // on the axis: the disk's closed form, no radial velocity
    return 0.5 * (1.0 + s / std::sqrt(a * a + s * s + eps2)) * cylinder.axis;
  }
  const double sum2 = (a + r) * (a + r);
  const double m = 4.0 * r * a / (sum2 + s * s + eps2);
  const double m0 = 4.0 * r * a / (sum2 + eps2);
  const double gap = a - r;
  const bool on_sheet = eps2 == 0.0 && std::abs(gap) < 1e-12 * a;
  const double k = std::sqrt(m);
  if (on_sheet && std::abs(s) < 1e-12 * a)  // the start circle of the exact sheet
    return 0.25 * cylinder.axis;
  // libstdc++'s elliptic integrals take the modulus k and, for the third kind, the
  // characteristic n as in 1 - n sin^2.
  const double big_k = std::comp_ellint_1(k);
  const double big_e = std::comp_ellint_2(k);
  const double t1 =
      on_sheet ? 0.5
               : 0.5 * (1.0 + gap * std::sqrt(1.0 + eps2 / sum2) / std::sqrt(gap * gap + eps2));
  const double third = on_sheet ? 0.0 : gap / (a + r) * std::comp_ellint_3(k, m0);
  const double u_s = 0.5 * (t1 + s * k / (2.0 * pi * std::sqrt(r * a)) * (big_k + third));
  const double u_r = -std::sqrt(a / r) / (2.0 * pi) * ((2.0 - m) / k * big_k - 2.0 / k * big_e);
  return u_s * cylinder.axis + u_r * (radial / r);
}

}  // namespace rotorstudio::inflow
