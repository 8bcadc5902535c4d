#pragma once
// Uniform momentum inflow (Glauert): lambda_i the same everywhere on the disk, from
// solveMomentumInflow (momentum_inflow.hpp).
#include "rotorstudio/inflow/inflow_model.hpp"
#include "rotorstudio/inflow/momentum_inflow.hpp"

namespace rotorstudio::inflow {

class UniformInflow : public InflowModel {
 public:
  // Validates options (InputError).
  explicit UniformInflow(const MomentumOptions& options = {});

  // Validates the state (InputError) and solves momentum theory; throws InflowNotConverged
  // (the model keeps its previous solution) if Newton fails.
  void update(const InflowState& state) override;
  double lambda(double x, double psi) const override;
  double inducedLambda(double x, double psi) const override;

  const MomentumSolution& solution() const { return solution_; }

 private:
  MomentumOptions options_;
  MomentumSolution solution_;
};

}  // namespace rotorstudio::inflow
