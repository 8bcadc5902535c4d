#pragma once
// What an inflow model is told about the rotor at each update (inflow_model.hpp). Plain values.
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace rotorstudio::inflow {

// Bound circulation on the aerodynamic grid, model units (Gamma / (Omega R^2), = c U c_l / 2 with
// c = c/R): gamma(j, k) at radius x[j] (r/R) and azimuth psi[k] (rad) of the reference blade.
struct CirculationGrid {
  std::vector<double> x;
  std::vector<double> psi;
  Eigen::MatrixXd gamma;  // x.size() rows, psi.size() columns
  // Height z / R of the blade's lifting line at (x[j], psi[k]) in shaft axes (precone and flap
  // deflection), the shape of gamma; empty: the blade lies in the shaft plane. Wake models
  // release their vortices from, and evaluate the inflow at, the deflected blade.
  Eigen::MatrixXd height;
  // Optional, both or neither (the shape of gamma): the induced inflow lambda_i the blade saw when
  // it produced gamma, and the sensitivity d gamma / d lambda_i of each section (negative: more
  // downwash, less lift). With them a wake model that resolves the blade's own near wake solves
  // it implicitly with the blade-element response (FreeWakeSolution::induced_lambda); the fixed
  // point does not depend on the sensitivity, only how fast it is reached.
  Eigen::MatrixXd induced;
  Eigen::MatrixXd sensitivity;
};

struct InflowState {
  double ct = 0.0;          // thrust coefficient T / (rho pi R^2 (Omega R)^2), shaft axes
  double mu = 0.0;          // advance ratio V cos(alpha_s) / (Omega R), >= 0
  double shaft_tilt = 0.0;  // forward shaft tilt alpha_s, rad, |alpha_s| < pi/2
  int blades = 4;           // Nb >= 1
  std::optional<CirculationGrid> circulation;  // for wake models; ignored by uniform and Drees

  // Throws InputError(source, field, problem) for a non-finite CT, a negative or non-finite mu,
  // |shaft_tilt| >= pi/2, blades < 1, or a circulation grid whose sizes do not agree (a height
  // grid and the induced/sensitivity pair, when given, the shape of gamma) or whose values are
  // not finite.
  void validate(const std::string& source = "inflow state") const;
};

}  // namespace rotorstudio::inflow
