#include "rotorstudio/inflow/drees_inflow.hpp"

#include <cmath>

#include "rotorstudio/inflow/uniform_inflow.hpp"

namespace rotorstudio::inflow {

DreesCoefficients dreesCoefficients(double mu, double lambda) {
  DreesCoefficients c;
  c.ky = -2.0 * mu;
  c.wake_skew = std::atan2(mu, lambda);
  if (mu == 0.0)
    return c;  // hover: kx = 0 (see header)
  const double root = std::hypot(mu, lambda);
  const double bracket = lambda > 0.0 ? mu * (1.0 / (root + lambda) - 1.8 * root)
                                      : ((1.0 - 1.8 * mu * mu) * root - lambda) / mu;
  c.kx = (4.0 / 3.0) * bracket;
  return c;
}

DreesInflow::DreesInflow(const MomentumOptions& options) : options_(options) {
  options_.validate();
}

void DreesInflow::update(const InflowState& state) {
  state.validate();
  momentum_ = solveMomentumInflowOrThrow(state, options_);
  coefficients_ = dreesCoefficients(state.mu, momentum_.lambda);
}

double DreesInflow::inducedLambda(double x, double psi) const {
  return momentum_.induced_lambda *
         (1.0 + coefficients_.kx * x * std::cos(psi) + coefficients_.ky * x * std::sin(psi));
}

double DreesInflow::lambda(double x, double psi) const {
  return momentum_.lambda - momentum_.induced_lambda + inducedLambda(x, psi);
}

void DreesInflow::lambdas(double psi, const std::vector<double>& x,
                          std::vector<double>& out) const {
  const double c = std::cos(psi), s = std::sin(psi);
  const double through = momentum_.lambda - momentum_.induced_lambda;
  const DreesCoefficients& k = coefficients_;
  out.resize(x.size());
  for (std::size_t j = 0; j < x.size(); ++j)
    out[j] = through + momentum_.induced_lambda * (1.0 + k.kx * x[j] * c + k.ky * x[j] * s);
}

}  // namespace rotorstudio::inflow
