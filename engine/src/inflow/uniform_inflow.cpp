#include "rotorstudio/inflow/uniform_inflow.hpp"

namespace rotorstudio::inflow {

UniformInflow::UniformInflow(const MomentumOptions& options) : options_(options) {
  options_.validate();
}

void UniformInflow::update(const InflowState& state) {
  state.validate();
  solution_ = solveMomentumInflowOrThrow(state, options_);
}

double UniformInflow::lambda(double /*x*/, double /*psi*/) const {
  return solution_.lambda;
}

double UniformInflow::inducedLambda(double /*x*/, double /*psi*/) const {
  return solution_.induced_lambda;
}

}  // namespace rotorstudio::inflow
