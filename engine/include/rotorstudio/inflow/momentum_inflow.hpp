#pragma once
// Glauert's momentum theory for a rotor in forward flight (Johnson 1980, ch. 4; Leishman
// 2006, ch. 2): with the through-flow lambda_c = mu tan(alpha_s),
//   lambda = lambda_c + lambda_i,   lambda_i = CT / (2 sqrt(mu^2 + lambda^2)),
// solved for lambda by Newton's method on
//   g(lambda) = lambda - lambda_c - CT / (2 sqrt(mu^2 + lambda^2)),
// safeguarded by bisection inside a bracket that always holds a root
// (for CT > 0: [lambda_c, max(lambda_c, 0) + sqrt(CT/2)]; CT < 0 by symmetry). In hover (mu = 0,
// hence lambda_c = 0) the root is the hover value lambda = sqrt(CT/2); CT = 0 gives lambda_i = 0.
#include <stdexcept>
#include <string>

#include "rotorstudio/inflow/inflow_state.hpp"

namespace rotorstudio::inflow {

struct MomentumOptions {
  double tolerance = 1e-12;  // on the Newton step |d lambda| and on |g|
  int max_iterations = 100;
  // Throws InputError(source, field, problem) unless tolerance > 0 and max_iterations >= 1.
  void validate(const std::string& source = "momentum options") const;
};

struct MomentumSolution {
  double lambda = 0.0;          // total inflow ratio, shaft axes, positive down
  double induced_lambda = 0.0;  // lambda_i
  int iterations = 0;
  double residual = 0.0;  // |g(lambda)|
  bool converged = false;
};

// The failure of an inflow iteration: the message names the rotor state and the residual.
class InflowNotConverged : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Solves the momentum equation for finite ct, mu >= 0 and |shaft_tilt| < pi/2 (not checked here:
// InflowState::validate does that). Never returns NaN for such inputs; converged is false when
// max_iterations was not enough.
MomentumSolution solveMomentumInflow(double ct, double mu, double shaft_tilt,
                                     const MomentumOptions& options = {});

// The momentum solution for a validated state, or InflowNotConverged naming the state: what every
// inflow model (uniform, linear, the free wake's first guess) starts from.
MomentumSolution solveMomentumInflowOrThrow(const InflowState& state,
                                            const MomentumOptions& options);

}  // namespace rotorstudio::inflow
