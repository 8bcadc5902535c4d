#pragma once
// Linear inflow of Drees (1949), the paper's model for cases I and II (Leishman 2006, linear inflow
// models; Johnson 1980, ch. 4):
//   lambda_i(x, psi) = lambda_0 (1 + kx x cos psi + ky x sin psi),
//   kx = (4/3) [(1 - 1.8 mu^2) sqrt(1 + (lambda/mu)^2) - lambda/mu]
//      = (4/3) (1 - cos chi - 1.8 mu^2) / sin chi,   ky = -2 mu,
// with the wake skew angle chi = atan2(mu, lambda) and lambda_0, lambda from the uniform
// momentum solution. psi = 0 points downstream, so kx > 0 puts more inflow over the rear of the
// disk.
//
// Hover limit: for lambda > 0 the bracket tends to 0 as mu -> 0 (kx ~ (4/3) mu / (2 lambda)), so
// kx -> 0, the axisymmetric hover inflow. It is evaluated in the algebraically equal form
//   kx = (4/3) mu [1 / (sqrt(mu^2 + lambda^2) + lambda) - 1.8 sqrt(mu^2 + lambda^2)]
// which has no division by mu and no cancellation. For lambda <= 0 (wake above the disk, chi >=
// 90 deg) the first form is used; it grows like 1/mu, and at mu = 0 exactly kx = 0.
#include "rotorstudio/inflow/inflow_model.hpp"
#include "rotorstudio/inflow/momentum_inflow.hpp"

namespace rotorstudio::inflow {

struct DreesCoefficients {
  double kx = 0.0;
  double ky = 0.0;
  double wake_skew = 0.0;  // chi = atan2(mu, lambda), rad
};

// For mu >= 0 and finite lambda; finite except for lambda < 0 with mu so small that |lambda|/mu
// overflows.
DreesCoefficients dreesCoefficients(double mu, double lambda);

class DreesInflow : public InflowModel {
 public:
  explicit DreesInflow(const MomentumOptions& options = {});

  // Validates the state, solves uniform momentum for lambda_0 and sets kx, ky.
  void update(const InflowState& state) override;
  double lambda(double x, double psi) const override;
  double inducedLambda(double x, double psi) const override;
  void lambdas(double psi, const std::vector<double>& x, std::vector<double>& out) const override;

  double lambda0() const { return momentum_.induced_lambda; }
  const DreesCoefficients& coefficients() const { return coefficients_; }
  const MomentumSolution& momentum() const { return momentum_; }

 private:
  MomentumOptions options_;
  MomentumSolution momentum_;
  DreesCoefficients coefficients_;
};

}  // namespace rotorstudio::inflow
