#pragma once
// Shape functions of the 15-degree-of-freedom beam element (Bir, Chopra et al. 1992, UMARC
// theory manual; docs/model.md section 3): w and v cubic Hermite (value and slope at both ends),
// phi quadratic Lagrange (ends and mid-point), u cubic Lagrange (ends and thirds).
//
// Local element order: [u(0), u(1/3), u(2/3), u(1), v(0), v'(0), v(1), v'(1),
//                       w(0), w'(0), w(1), w'(1), phi(0), phi(1/2), phi(1)].
#include <Eigen/Core>

namespace rotorstudio::structure::detail {

inline constexpr int kElementDofs = 15;
using ElementVector = Eigen::Matrix<double, kElementDofs, 1>;
using ElementMatrix = Eigen::Matrix<double, kElementDofs, kElementDofs>;

// Point variables s = [u, v, w, v', w', phi] and strain variables
// g = [u', v', w', v'', w'', phi, phi'] as linear maps of the element DOFs.
inline constexpr int kPointVars = 6;
inline constexpr int kStrainVars = 7;
using PointMap = Eigen::Matrix<double, kPointVars, kElementDofs>;
using StrainMap = Eigen::Matrix<double, kStrainVars, kElementDofs>;

struct ShapeMaps {
  PointMap point = PointMap::Zero();
  StrainMap strain = StrainMap::Zero();
};

// The maps at local coordinate xi in [0, 1] of an element of length `length`.
ShapeMaps shapeMaps(double xi, double length);

}  // namespace rotorstudio::structure::detail
