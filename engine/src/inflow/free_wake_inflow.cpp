#include "rotorstudio/inflow/free_wake_inflow.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "rotorstudio/inflow/uniform_inflow.hpp"
#include "rotorstudio/input_error.hpp"

namespace rotorstudio::inflow {

FreeWakeInflow::FreeWakeInflow(const FreeWakeConfig& config, numerics::ThreadPool* pool,
                               const MomentumOptions& momentum)
    : wake_(config, pool), momentum_options_(momentum) {
  momentum_options_.validate();
}

void FreeWakeInflow::update(const InflowState& state) {
  update(state, wake_.config().settings.tolerance);
}

void FreeWakeInflow::update(const InflowState& state, double tolerance) {
  state.validate();
  const MomentumSolution momentum = solveMomentumInflowOrThrow(state, momentum_options_);
  if (!state.circulation) {
    momentum_ = momentum;
    uses_wake_ = false;
    return;
  }
  FreeWakeSolution solution =
      wake_.solve(state, solution_->geometry.empty() ? nullptr : &solution_->geometry, tolerance);
  if (!solution.converged) {
    std::ostringstream message;
    message.precision(6);
    message << "free wake did not converge in " << solution.iterations << " iterations (RMS change "
            << solution.rms_change << " R, tolerance " << tolerance << " R; CT = " << state.ct
            << ", mu = " << state.mu << ", shaft tilt = " << state.shaft_tilt << " rad)";
    throw InflowNotConverged(message.str());
  }
  momentum_ = momentum;
  solution_ = std::make_shared<const FreeWakeSolution>(std::move(solution));
  uses_wake_ = true;
  through_flow_ = state.mu * std::tan(state.shaft_tilt);
  x_ = state.circulation->x;
  psi_ = state.circulation->psi;
  induced_ = solution_->induced_lambda;
  induced_for_ = *state.circulation;
}

void FreeWakeInflow::updateFrozenGeometry(const InflowState& state) {
  state.validate();
  if (!state.circulation)
    throw InputError("free wake", "circulation", "a frozen-geometry update needs the circulation");
  if (solution_->geometry.empty())
    throw InputError("free wake", "circulation", "no wake geometry to freeze yet");
  const CirculationGrid& circulation = *state.circulation;
  const auto same = [](const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
    return a.rows() == b.rows() && a.cols() == b.cols() && a == b;
  };
  const bool unchanged = induced_for_ && induced_for_->x == circulation.x &&
                         induced_for_->psi == circulation.psi &&
                         same(induced_for_->gamma, circulation.gamma) &&
                         same(induced_for_->induced, circulation.induced) &&
                         same(induced_for_->sensitivity, circulation.sensitivity);
  Eigen::MatrixXd induced = unchanged ? induced_ : solution_->inducedInflow(circulation);
  momentum_ = solveMomentumInflowOrThrow(state, momentum_options_);
  induced_ = std::move(induced);
  induced_for_ = circulation;
  uses_wake_ = true;
  through_flow_ = state.mu * std::tan(state.shaft_tilt);
  x_ = state.circulation->x;
  psi_ = state.circulation->psi;
}

void FreeWakeInflow::resume(std::shared_ptr<const FreeWakeSolution> solution,
                            const InflowState& state) {
  if (!solution)
    throw InputError("free wake", "resume", "no wake solution");
  if (!wake_.fitsGrid(solution->geometry) || solution->influence.axial.empty()) {
    throw InputError("free wake", "resume",
                     "the wake solution is not a finite geometry on this wake's grid, or has no "
                     "influence coefficients");
  }
  const std::shared_ptr<const FreeWakeSolution> kept = std::move(solution_);
  solution_ = std::move(solution);
  induced_for_.reset();
  try {
    updateFrozenGeometry(state);
  } catch (...) {
    solution_ = kept;  // the model stays as it was
    throw;
  }
}

double FreeWakeInflow::inducedLambda(double x, double psi) const {
  if (!uses_wake_)
    return momentum_.induced_lambda;
  return interpolate(x, azimuthWeights(psi_, psi));
}

double FreeWakeInflow::interpolate(double x, const AzimuthWeights& w) const {
  // Linear in x, clamped at the end stations.
  std::size_t j0 = 0, j1 = 0;
  double t = 0.0;
  if (x_.size() > 1 && x > x_.front()) {
    if (x >= x_.back()) {
      j0 = j1 = x_.size() - 1;
    } else {
      const auto upper = std::upper_bound(x_.begin(), x_.end(), x);
      j1 = static_cast<std::size_t>(upper - x_.begin());
      j0 = j1 - 1;
      t = (x - x_[j0]) / (x_[j1] - x_[j0]);
    }
  }
  const auto at = [&](std::size_t j, std::size_t k) {
    return induced_(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(k));
  };
  const double lower = w.w0 * at(j0, w.k0) + w.w1 * at(j0, w.k1);
  const double upper = w.w0 * at(j1, w.k0) + w.w1 * at(j1, w.k1);
  return (1.0 - t) * lower + t * upper;
}

double FreeWakeInflow::lambda(double x, double psi) const {
  if (!uses_wake_)
    return momentum_.lambda;
  return through_flow_ + inducedLambda(x, psi);
}

void FreeWakeInflow::lambdas(double psi, const std::vector<double>& x,
                             std::vector<double>& out) const {
  if (!uses_wake_) {
    out.assign(x.size(), momentum_.lambda);
    return;
  }
  const AzimuthWeights w = azimuthWeights(psi_, psi);
  out.resize(x.size());
  for (std::size_t j = 0; j < x.size(); ++j)
    out[j] = through_flow_ + interpolate(x[j], w);
}

}  // namespace rotorstudio::inflow
