#include "rotorstudio/inflow/inflow_state.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "aero/check_input.hpp"
#include "rotorstudio/input_error.hpp"

namespace rotorstudio::inflow {

void InflowState::validate(const std::string& source) const {
  using aero::detail::requireFinite;
  requireFinite(source, "ct", ct);
  aero::detail::requireNonnegative(source, "mu", mu);
  requireFinite(source, "shaft_tilt", shaft_tilt);
  if (std::abs(shaft_tilt) >= 0.5 * std::numbers::pi) {
    throw InputError(source, "shaft_tilt", "must lie strictly between -pi/2 and pi/2 rad");
  }
  if (blades < 1) {
    throw InputError(source, "blades", "must be at least 1 (got " + std::to_string(blades) + ")");
  }
  if (!circulation)
    return;
  const CirculationGrid& grid = *circulation;
  if (static_cast<std::size_t>(grid.gamma.rows()) != grid.x.size() ||
      static_cast<std::size_t>(grid.gamma.cols()) != grid.psi.size()) {
    throw InputError(source, "circulation", "gamma must have one row per x and one column per psi");
  }
  for (const double v : grid.x)
    requireFinite(source, "circulation.x", v);
  for (const double v : grid.psi)
    requireFinite(source, "circulation.psi", v);
  if (!grid.gamma.allFinite()) {
    throw InputError(source, "circulation.gamma", "must be finite numbers");
  }
  const auto check = [&](const Eigen::MatrixXd& m, const std::string& field) {
    if (m.size() == 0)
      return;
    if (m.rows() != grid.gamma.rows() || m.cols() != grid.gamma.cols())
      throw InputError(source, field, "must have the shape of gamma (or be empty)");
    if (!m.allFinite())
      throw InputError(source, field, "must be finite numbers");
  };
  check(grid.height, "circulation.height");
  check(grid.induced, "circulation.induced");
  check(grid.sensitivity, "circulation.sensitivity");
  if ((grid.induced.size() == 0) != (grid.sensitivity.size() == 0)) {
    throw InputError(source, "circulation.sensitivity",
                     "the induced inflow and the sensitivity come together (both or neither)");
  }
}

}  // namespace rotorstudio::inflow
