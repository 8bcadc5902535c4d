#pragma once
// Propulsive trim equations (docs/model.md section 7; Johnson 1980, ch. 8; UMARC): the vehicle's
// three force and three moment equilibrium equations with the rotor's steady hub loads, the
// fuselage drag, the weight and the tail-rotor thrust, in shaft axes, model units.
//
// Shaft attitude: forward tilt alpha_s and starboard roll phi_s, shaft-to-inertial rotation
// R = R_y(-alpha_s) R_x(-phi_s), so positive angles tilt the shaft axis forward and to starboard.
// Residual e = [forces; moments about the centre of gravity], divided by the weight:
//   F_hub + R^T (D, 0, 0) + R^T (0, 0, -W) + (0, T_tr, 0) = 0,
//   M_hub + r_hub x F_hub + r_tr x (0, T_tr, 0) = 0,
// with the hub at r_hub = (-x_cg, 0, h) from the centre of gravity (h = cg_below_hub, x_cg =
// cg_aft_of_hub), the tail rotor at r_tr = (l_tr - x_cg, 0, h) (assumed at hub height), the
// fuselage drag D = kappa (1/2) (mu / cos alpha_s)^2 f/A acting at the centre of gravity, and
// kappa = gamma Nb / (3 a sigma) converting rotor coefficients to model units.
#include <array>

#include "rotorstudio/aeroelastic/operating_point.hpp"
#include "rotorstudio/loads/load_vector.hpp"
#include "rotorstudio/model/rotor_spec.hpp"

namespace rotorstudio::trim {

// Rotor coefficient (C_T, C_Q, ...) to model units (force by m0 Omega^2 R^2, moment by
// m0 Omega^2 R^3): gamma Nb / (3 a sigma), a the lift slope that defines the Lock number.
double coefficientScale(const model::RotorSpec& rotor);
// The weight in model units: the target thrust (CT/sigma) gamma Nb / (3 a).
double weight(const model::RotorSpec& rotor);

class PropulsiveTrim {
 public:
  explicit PropulsiveTrim(const model::RotorSpec& rotor);

  // e(F_hub, M_hub; alpha_s, phi_s, T_tr) as above, divided by the weight.
  std::array<double, 6> residual(const loads::LoadVector& steady_hub,
                                 const aeroelastic::OperatingPoint& op, double tail_thrust) const;

  // The shaft-axis thrust the force equations require at this attitude (weight and drag
  // resolved on the shaft axis), model units.
  double requiredThrust(const aeroelastic::OperatingPoint& op) const;

  double weight() const { return weight_; }
  double drag(double shaft_tilt) const;

 private:
  double weight_, drag_coefficient_, mu_;
  double hub_x_, hub_z_, tail_x_;
};

}  // namespace rotorstudio::trim
