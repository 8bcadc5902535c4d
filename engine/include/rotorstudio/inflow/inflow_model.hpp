#pragma once
// InflowModel: the induced inflow over the rotor disk, as the response and trim code sees it.
//
// Contract: update() receives the rotor state (and, for wake models, the bound circulation on
// the aerodynamic grid) and recomputes the inflow; lambda(x, psi) then returns the total inflow
// ratio in shaft axes, positive down through the disk (docs/model.md section 1):
//   lambda = mu tan(alpha_s) + lambda_i(x, psi),
// at x = r/R and azimuth psi (rad, psi = 0 downstream, 90 deg advancing side). Before the first
// update an implementation returns 0 everywhere. Implementations hold plain values only, so a
// copy is an independent model; update() throws InputError for a bad state and
// InflowNotConverged (momentum_inflow.hpp) when its iteration fails.
#include <vector>

#include "rotorstudio/inflow/inflow_state.hpp"

namespace rotorstudio::inflow {

class InflowModel {
 public:
  virtual ~InflowModel() = default;

  virtual void update(const InflowState& state) = 0;
  // Total inflow ratio at (x, psi).
  virtual double lambda(double x, double psi) const = 0;
  // Induced part lambda_i(x, psi).
  virtual double inducedLambda(double x, double psi) const = 0;
  // out[j] = lambda(x[j], psi) for all j, the same values; a model overrides it where the
  // azimuth's share of the work (its sine and cosine, its interpolation weights) can be done once.
  virtual void lambdas(double psi, const std::vector<double>& x, std::vector<double>& out) const;
  // Whether the model resolves the tip vortex itself (a wake model): a tip-loss factor on the
  // airloads would then count it twice.
  virtual bool resolvesTipVortex() const { return false; }

 protected:
  InflowModel() = default;
  InflowModel(const InflowModel&) = default;
  InflowModel& operator=(const InflowModel&) = default;
};

}  // namespace rotorstudio::inflow
