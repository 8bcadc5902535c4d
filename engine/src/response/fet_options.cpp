#include "rotorstudio/response/fet_options.hpp"

#include "aero/check_input.hpp"
#include "response/check_count.hpp"

namespace rotorstudio::response {

void FetOptions::validate(const std::string& source) const {
  detail::requireAtLeast(source, "elements", elements, 1);
  detail::requireAtLeast(source, "order", order, 1);
  if (quadrature_points != 0)
    detail::requireAtLeast(source, "quadrature_points", quadrature_points, order + 1);
  aero::detail::requirePositive(source, "tolerance", tolerance);
  aero::detail::requirePositive(source, "change_floor", change_floor);
  aero::detail::requirePositive(source, "residual_tolerance", residual_tolerance);
  detail::requireAtLeast(source, "max_iterations", max_iterations, 1);
  detail::requireAtLeast(source, "jacobian_interval", jacobian_interval, 1);
  detail::requireAtLeast(source, "tangent_stride", tangent_stride, 1);
  detail::requireAtLeast(source, "first_jacobian_tangent_stride", first_jacobian_tangent_stride, 0);
  aero::detail::requirePositive(source, "slow_convergence_ratio", slow_convergence_ratio);
}

}  // namespace rotorstudio::response
