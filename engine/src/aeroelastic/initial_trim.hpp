#pragma once
// A starting point for the trim: rigid-blade flapping with uniform inflow (Johnson 1980,
// ch. 5; docs/validation.md item 7, nu = 1), controls such that the thrust meets the weight and the
// tip-path plane stays perpendicular to the shaft, and the shaft tilted to balance the drag.
#include "rotorstudio/aeroelastic/operating_point.hpp"
#include "rotorstudio/model/rotor_spec.hpp"

namespace rotorstudio::aeroelastic::detail {

OperatingPoint initialTrim(const model::RotorSpec& rotor, double weight, double drag);

}  // namespace rotorstudio::aeroelastic::detail
