#pragma once
// Leishman-Beddoes unsteady attached flow with Kirchhoff trailing-edge separation
// (Leishman & Beddoes 1989, "A semi-empirical model for dynamic stall", J. AHS 34(3);
// Leishman 2006, Principles of Helicopter Aerodynamics, ch. 8 and 9; docs/model.md section 5 (b)).
//
// Circulatory part, by Duhamel superposition of phiC(s) = 1 - A1 e^{-b1 beta^2 s}
// - A2 e^{-b2 beta^2 s} on the three-quarter-chord angle alpha_3/4 (IndicialInput):
//   alpha_e = alpha_3/4 - X - Y,
//   X' = A1 alpha_3/4' - b1 beta^2 X,   Y' = A2 alpha_3/4' - b2 beta^2 Y,
//   c_n^C = c_n,alpha alpha_e ((1 + sqrt f'')/2)^2,   c_n,alpha = lift_slope / beta,
// with f'' the separation point f(alpha_e) (kirchhoff.hpp) lagged by T_f:
//   f''' = (f(alpha_e) - f'') / T_f.
// (The Beddoes pressure lag T_p is not modelled: alpha_e, which already carries the
// circulatory lag, drives the separation point directly.)
// Non-circulatory (impulsive) part, first-order responses with their own time constants
// T_alpha = K_alpha T_I and T_q = K_q T_I (in semi-chords T_I = 2M;
// Leishman & Beddoes 1989; Leishman 2006 ch. 8):
//   K_alpha = 0.75 / ((1 - M) + pi beta^2 M^2 (A1 b1 + A2 b2)),
//   K_q     = 0.75 / ((1 - M) + 2 pi beta^2 M^2 (A1 b1 + A2 b2)),
//   cn_alpha' = (8 K_alpha alpha' - cn_alpha) / T_alpha    (step: 4 alpha / M, piston theory),
//   cn_q'     = (2 K_q q' - cn_q) / T_q,  q = 2 pitch_rate = theta_dot c / V   (step: q / M).
// The Mach number in T_I is floored at 1e-3 so the impulsive time constants stay positive at
// M -> 0 (the response is then instantaneous on any practical step); M is capped at 0.9.
//
// Outputs: c_n = c_n^C + cn_alpha + cn_q, taken as the lift coefficient (normal to the relative
// wind, small-angle identification of c_n and c_l as in Leishman 2006 ch. 8);
// c_d = cd0 + cd2 alpha_e^2 (attached-flow polar at the effective angle);
// c_m = cm0 - cn_alpha / 4 (the alpha-rate impulsive load acts at the half chord; the
// circulatory load at the quarter chord). Circulatory moment and pitch-rate moment terms and
// the dynamic-stall vortex are not modelled.
//
// Two ways to drive it:
// - advance(): the recursive (exponential-integrator) update of Leishman 2006 ch. 8, in
//   its exact form for an input varying linearly over the step: with E = exp(-b beta^2 ds),
//   X_n = E X_{n-1} + A1 d(alpha_3/4) (1 - E) / (b beta^2 ds); the same for Y, the impulsive
//   states and the separation lag. Unconditionally stable; ds = 0 applies a step change.
// - derivative(): d state / ds from the state, its input and the input rate, for a finite
//   element in time or any ODE integrator.
// In the steady limit (constant input) alpha_e -> alpha_3/4, the impulsive terms -> 0 and
// c_n -> c_n,alpha alpha_3/4 ((1 + sqrt f(alpha_3/4))/2)^2, the static Kirchhoff curve.
#include <array>
#include <cstddef>

#include "rotorstudio/aero/airfoil.hpp"
#include "rotorstudio/aero/indicial_options.hpp"
#include "rotorstudio/aero/indicial_state.hpp"
#include "rotorstudio/aero/section_loads.hpp"

namespace rotorstudio::aero {

// The linear part of one advance() step: each memory variable v of {X, Y, cn_alpha, cn_q} moves
// as v_new = decay[v] v_old + gain[v] (u_new - u_old), its input u being alpha_3/4 for X and Y,
// alpha for cn_alpha and pitch_rate for cn_q. What a solver needs to linearise the memory along
// a trajectory (the separation point f is not included).
struct MemoryStep {
  enum Variable : std::size_t { kX = 0, kY, kCnAlpha, kCnQ };
  std::array<double, 4> decay{}, gain{};
  double ds = 0.0;     // the step's length in semi-chords
  bool reset = false;  // the memory was reset (reverse flow: unsteady_section.hpp); decays 0
};

// One step of the separation point's lag: the new f'' and the weight of the old one in it.
struct SeparationLagStep {
  double f = 1.0, decay = 0.0;
};

struct UnsteadyCoefficients {
  double alpha_effective = 0.0;    // alpha_e, rad
  double cn_circulatory = 0.0;     // c_n^C including separation
  double cn_noncirculatory = 0.0;  // cn_alpha + cn_q
  double separation_point = 1.0;   // lagged f''
  SectionCoefficients section;     // cl = c_n, cd, cm as above
};

class IndicialModel {
 public:
  // Validates options (InputError). The airfoil is used as given (its reader validates it).
  IndicialModel(const Airfoil& airfoil, const IndicialOptions& options);

  // The equilibrium state for a constant input: X = Y = 0, no impulsive load, f'' = f(alpha_3/4).
  IndicialState steadyState(const IndicialInput& input) const;

  // Loads at the state (at state.input).
  UnsteadyCoefficients coefficients(const IndicialState& state) const;

  // Advances state from state.input to next over ds >= 0 semi-chords (input linear in between,
  // coefficients at next.mach) and returns the loads at next.
  UnsteadyCoefficients advance(IndicialState& state, const IndicialInput& next, double ds) const;
  // The same step without the loads (a march that only needs the memory), returning its linear
  // part (memoryStep(next.mach, ds)).
  MemoryStep advanceState(IndicialState& state, const IndicialInput& next, double ds) const;
  // advanceState() without the separation point: X, Y, the impulsive states and the input move
  // to `next`, f'' stays (a march that lags it afterwards, with lagSeparation).
  MemoryStep advanceLinear(IndicialState& state, const IndicialInput& next, double ds) const;
  // The separation point's lag over ds semi-chords from f'' = f, its target f(alpha_e)
  // (kirchhoff.hpp) moving linearly from target_from to target_to: advanceState()'s f''.
  SeparationLagStep lagSeparation(double f, double target_from, double target_to, double ds) const;

  // The gains of an advance() step of ds semi-chords ending at Mach `mach`.
  MemoryStep memoryStep(double mach, double ds) const;

  // d state / ds at (state, state.input) given the input rate.
  IndicialDerivative derivative(const IndicialState& state, const IndicialInputRate& rate) const;

  const Airfoil& airfoil() const { return airfoil_; }
  const IndicialOptions& options() const { return options_; }

 private:
  struct MachTerms {
    double decay1, decay2;      // b1 beta^2, b2 beta^2
    double d_alpha, d_q;        // 0.75 / K_alpha, 0.75 / K_q
    double rate_alpha, rate_q;  // 1 / T_I: the impulsive time constants' inverses, per semi-chord
    double per_mach;            // 1 / M with the M of T_I (floored)
  };
  MachTerms machTerms(double mach) const;

  Airfoil airfoil_;
  IndicialOptions options_;
};

}  // namespace rotorstudio::aero
