#include "rotorstudio/inflow/momentum_inflow.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "aero/check_input.hpp"
#include "rotorstudio/input_error.hpp"

namespace rotorstudio::inflow {

void MomentumOptions::validate(const std::string& source) const {
  aero::detail::requirePositive(source, "tolerance", tolerance);
  if (max_iterations < 1) {
    throw InputError(source, "max_iterations",
                     "must be at least 1 (got " + std::to_string(max_iterations) + ")");
  }
}

MomentumSolution solveMomentumInflow(double ct, double mu, double shaft_tilt,
                                     const MomentumOptions& options) {
  const double through_flow = mu * std::tan(shaft_tilt);
  MomentumSolution solution;
  if (ct == 0.0) {
    solution.lambda = through_flow;
    solution.converged = true;
    return solution;
  }
  // Solve for eta = sign * lambda with thrust t = |CT| > 0 and through-flow c = sign * lambda_c:
  // g(eta) = eta - c - t / (2 sqrt(mu^2 + eta^2)), increasing through its root in [lo, hi].
  const double sign = ct > 0.0 ? 1.0 : -1.0;
  const double t = sign * ct;
  const double c = sign * through_flow;
  const auto gOf = [&](double eta) {
    const double root = std::hypot(mu, eta);
    return root > 0.0 ? eta - c - t / (2.0 * root) : -std::numeric_limits<double>::infinity();
  };
  double lo = c;
  double hi = std::max(c, 0.0) + std::sqrt(0.5 * t);
  double eta = hi;
  double g = gOf(eta);
  for (int iteration = 1; iteration <= options.max_iterations; ++iteration) {
    solution.iterations = iteration;
    if (g == 0.0) {
      solution.converged = true;
      break;
    }
    (g > 0.0 ? hi : lo) = eta;
    const double root = std::hypot(mu, eta);
    const double slope = 1.0 + t * eta / (2.0 * root * root * root);
    double next = eta - g / slope;
    if (!(next > lo && next < hi))
      next = 0.5 * (lo + hi);  // also catches NaN
    const double step = next - eta;
    eta = next;
    g = gOf(eta);
    if (std::abs(step) <= options.tolerance && std::abs(g) <= options.tolerance) {
      solution.converged = true;
      break;
    }
  }
  solution.lambda = sign * eta;
  solution.induced_lambda = solution.lambda - through_flow;
  solution.residual = std::abs(g);
  return solution;
}

MomentumSolution solveMomentumInflowOrThrow(const InflowState& state,
                                            const MomentumOptions& options) {
  const MomentumSolution solution =
      solveMomentumInflow(state.ct, state.mu, state.shaft_tilt, options);
  if (!solution.converged) {
    std::ostringstream message;
    message.precision(6);
    message << "momentum inflow did not converge in " << solution.iterations
            << " iterations (CT = " << state.ct << ", mu = " << state.mu
            << ", shaft tilt = " << state.shaft_tilt << " rad, residual " << solution.residual
            << ")";
    throw InflowNotConverged(message.str());
  }
  return solution;
}

}  // namespace rotorstudio::inflow
