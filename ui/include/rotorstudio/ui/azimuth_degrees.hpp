#pragma once
// An azimuth in degrees as plots and CSV files show it. The engine's azimuths are k 2 pi / N in
// radians; converted, they carry the conversion's rounding (14.999999999999998 for 15 deg), which
// rounding to 1e-9 deg removes, far below any azimuth step.
#include <cmath>
#include <numbers>

namespace rotorstudio::ui {

inline double azimuthDegrees(double psi_rad) {
  constexpr double kScale = 1e9;
  return std::round(psi_rad * (180.0 / std::numbers::pi) * kScale) / kScale;
}

}  // namespace rotorstudio::ui
