#pragma once
// Inputs and states of the Leishman-Beddoes indicial model (see indicial_model.hpp). Time is s,
// the distance travelled in semi-chords: ds = 2 U dpsi / (c/R) in rotor units.

namespace rotorstudio::aero {

// The input at one instant.
struct IndicialInput {
  double alpha = 0.0;       // angle of attack at the pitch axis (quarter chord), rad; includes
                            // plunge (U_P) and inflow, FlowAngles::alpha
  double pitch_rate = 0.0;  // d theta / ds, rad per semi-chord (nose up positive)
  double mach = 0.0;        // local Mach number
  // Angle of attack at the three-quarter chord, the input of the circulatory response:
  // alpha + b theta' / V = alpha + pitch_rate (pitch axis at the quarter chord).
  double alphaThreeQuarter() const { return alpha + pitch_rate; }
};

// The rates of the input, for the derivative form.
struct IndicialInputRate {
  double alpha = 0.0;       // d alpha / ds
  double pitch_rate = 0.0;  // d pitch_rate / ds = d^2 theta / ds^2
};

// The model's memory. The dynamic variables are x, y, cn_alpha, cn_q and f; `input` is the input
// at which they hold (the previous input, for the recursive update).
struct IndicialState {
  double x = 0.0;         // circulatory deficiency function X (A1 term), rad
  double y = 0.0;         // circulatory deficiency function Y (A2 term), rad
  double cn_alpha = 0.0;  // non-circulatory normal force from alpha rate
  double cn_q = 0.0;      // non-circulatory normal force from pitch acceleration
  double f = 1.0;         // lagged trailing-edge separation point f'' in [0.04, 1]
  IndicialInput input;

  // The effective angle of the circulatory response, alpha_e = alpha_3/4 - X - Y, rad.
  double effectiveAngle() const { return input.alphaThreeQuarter() - x - y; }
};

// d/ds of the dynamic variables of IndicialState, same units per semi-chord.
struct IndicialDerivative {
  double x = 0.0;
  double y = 0.0;
  double cn_alpha = 0.0;
  double cn_q = 0.0;
  double f = 0.0;
};

}  // namespace rotorstudio::aero
