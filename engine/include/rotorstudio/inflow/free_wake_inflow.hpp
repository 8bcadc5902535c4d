#pragma once
// FreeWakeInflow: the free vortex wake (free_wake.hpp) behind the InflowModel interface
// (inflow_model.hpp), the paper's case III inflow.
//
// update(state):
// - validates the state (InputError) and solves uniform momentum theory for state.ct (always:
//   its lambda_0 convects the inboard sheet, and it is the fallback below);
// - without state.circulation the model is the uniform momentum inflow (as UniformInflow), so
//   the first trim iteration, before any airloads exist, has a sensible inflow;
// - with it, solves the wake geometry, warm-started from the previous wake solution when there
//   is one (resetWake() forgets it), and samples lambda_i on the circulation's grid. A blow-up or
//   a wake that does not converge within max_iterations throws InflowNotConverged and leaves the
//   model as it was.
// updateFrozenGeometry(state) re-evaluates lambda_i for a new circulation on the same grid with
// the wake geometry of the last solve (influence coefficients times circulation; no relaxation).
// resume(solution, state) adopts a wake solution of an earlier model with the same wake grid (an
// optimizer's baseline) as if it were the last solve, then updates as updateFrozenGeometry: a
// nearby design starts its trim on that wake's inflow and its first wake solve from that geometry.
//
// lambda(x, psi) = mu tan(alpha_s) + inducedLambda(x, psi), and inducedLambda interpolates the
// grid values bilinearly: linearly in x (clamped to the end stations outside [x_0, x_last]) and
// periodically in psi. Before the first update both return 0 (the InflowModel contract).
// Copies are independent models; they share the thread pool, which is not owned, and the last
// wake solution, which is immutable.
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "rotorstudio/inflow/free_wake.hpp"
#include "rotorstudio/inflow/inflow_model.hpp"
#include "rotorstudio/inflow/momentum_inflow.hpp"

namespace rotorstudio::inflow {

class FreeWakeInflow : public InflowModel {
 public:
  // Validates the configuration and the momentum options (InputError).
  explicit FreeWakeInflow(const FreeWakeConfig& config, numerics::ThreadPool* pool = nullptr,
                          const MomentumOptions& momentum = {});

  void update(const InflowState& state) override;
  // update() with the geometry converged to an RMS change of `tolerance` (R) instead of the
  // configuration's: a looser one for a circulation that is itself a first guess.
  void update(const InflowState& state, double tolerance);
  // As update() with the geometry frozen: needs state.circulation on the grid of the last wake
  // solve (InputError otherwise, or if there is no wake solution yet). The induced inflow is
  // re-evaluated only for a circulation other than the one it was last evaluated for (a trim at
  // a frozen wake changes only the through-flow: with the near wake's implicit step each
  // re-evaluation is a dense LU of the grid's size).
  void updateFrozenGeometry(const InflowState& state);
  // Adopts `solution` (a converged solve of a wake with this grid: InputError if its geometry's
  // grid differs or it has no influence coefficients), then updateFrozenGeometry(state).
  void resume(std::shared_ptr<const FreeWakeSolution> solution, const InflowState& state);
  double lambda(double x, double psi) const override;
  double inducedLambda(double x, double psi) const override;
  void lambdas(double psi, const std::vector<double>& x, std::vector<double>& out) const override;
  // The wake resolves the blade's own tip vortex next to the blade (every NearWake has it), so
  // the airloads apply no tip-loss factor.
  bool resolvesTipVortex() const override { return true; }

  // Whether the values come from the wake (false: uniform momentum or not updated yet).
  bool usesWake() const { return uses_wake_; }
  // The last wake solution (empty geometry before the first wake solve).
  const FreeWakeSolution& wake() const { return *solution_; }
  // The same, shared (never null): what resume() takes.
  std::shared_ptr<const FreeWakeSolution> sharedWake() const { return solution_; }
  const MomentumSolution& momentum() const { return momentum_; }
  // FreeWake::meanInflowBetweenBlades on the last wake's geometry for `state` (its circulation);
  // InputError before the first wake solve.
  double meanInflowBetweenBlades(const InflowState& state) const {
    return wake_.meanInflowBetweenBlades(state, solution_->geometry);
  }
  // The next wake solve starts from the prescribed wake instead of the last geometry.
  void resetWake() {
    solution_ = std::make_shared<const FreeWakeSolution>();
    induced_for_.reset();
  }

 private:
  // The induced inflow at x on the grid azimuth interpolation w (linear in x, clamped at the end
  // stations).
  double interpolate(double x, const AzimuthWeights& w) const;

  FreeWake wake_;
  MomentumOptions momentum_options_;
  MomentumSolution momentum_;
  std::shared_ptr<const FreeWakeSolution> solution_ = std::make_shared<const FreeWakeSolution>();
  // The circulation induced_ was evaluated for on solution_ (none: evaluate again).
  std::optional<CirculationGrid> induced_for_;
  bool uses_wake_ = false;
  double through_flow_ = 0.0;
  std::vector<double> x_, psi_;
  Eigen::MatrixXd induced_;
};

}  // namespace rotorstudio::inflow
