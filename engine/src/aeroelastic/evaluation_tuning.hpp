#pragma once
// The numerical settings of one aeroelastic evaluation (rotor_evaluation.cpp) that are not the
// user's: the trim's Newton steps, how tightly each response solve is converged for what it is
// used for, the sampling of the trim's loads, and the trim-wake coupling. Each comment says what
// the value does and why it is this value now; the measurements that chose them are in
// CHANGELOG.md (by engine version). The regression baseline
// (tests/validation/regression_baseline.json) shows any change of them in the results.
#include <array>

namespace rotorstudio::aeroelastic {

struct EvaluationTuning {
  // --- Trim Newton ---
  // Largest change of a control or the shaft tilt per trim iteration (rad, 2 deg): keeps the
  // periodic response's Newton within reach of its warm start. The roll is not limited: it
  // enters the trim equations alone, not the response.
  double max_angle_step = 0.035;
  // Inexact Newton: a trim step's response is converged to trim_forcing times the trim residual
  // before the step (normalised loads move by about the response's relative error), between the
  // FET tolerance and loosest_trim_solve. 3e-2 is about the trim Jacobian's own error (the
  // baseline's residual falls 25-45 times per iteration); a step landing within the trim
  // tolerance from a looser response is re-solved at the full tolerance before it is accepted.
  double trim_forcing = 3e-2;
  double loosest_trim_solve = 1e-4;
  // When a trim runs out of its iterations: the blade's bending and torsion stiffnesses (EIy,
  // EIz, GJ of every section) times these factors in turn, each stage trimmed from rest (the
  // first) or from the stage before, and the blade itself from the last (a continuation in
  // stiffness, continuation.cpp). A decade in four geometric stages: the preset times
  // 100 at mu 0.4, CT/sigma 0.12 trims directly at a tenth of its stiffness and then through
  // these stages in 10-12 trim iterations each (4 modes), where its own trim cycles at a fold of
  // the trimmed thrust (docs/model.md section 7; docs/validation.md, the sweep).
  std::array<double, 4> continuation_stiffness = {0.1, 0.17783, 0.31623, 0.56234};
  // A periodic response that does not converge: the rotor with these modal structural damping
  // ratios in turn (those above its own), then as given (continuation.cpp). The preset times 100,
  // flap-hinged, 4 modes, at mu 0.4, CT/sigma 0.12 fails in the 12th trim step with no damping
  // (its torsion mode at 36.7 /rev has none from the air there: Floquet decay rate 0.0000) and
  // trims at each of these stages in 19, 9, 8 and 8 trim iterations, then as given in 7.
  std::array<double, 4> continuation_damping = {0.005, 0.002, 0.001, 0.0005};
  // An evaluation's first solve, from rest or warm-started: 1e-6 leaves 3e-4 of a Jacobian
  // column's error from rest (below the column's own) and is below the forcing of the trim step
  // that follows a warm start (trim_forcing times a residual of about 1e-4 at a nearby design).
  double starting_solve_tolerance = 1e-6;
  // The trim Jacobian's finite-difference columns (steps of 1e-4) to an estimated 3e-4
  // (FetOptions::estimated_stop): one correction from the base solution, the linearised
  // sensitivity, off by the cached Jacobian's contraction rate; the trim Jacobian is some 4 %
  // off at the solution anyway (its columns are taken at the start).
  double jacobian_column_tolerance = 3e-4;

  // --- Periodic response (finite elements in time) ---
  // Modified Newton's Jacobian reuse: warm-started solves are close to the solution and rebuild
  // it only when convergence slows; solves from rest every 3 iterations.
  int warm_jacobian_interval = 20;
  int cold_jacobian_interval = 3;
  // FET tangents at about 12 points per revolution (FetOptions::tangent_stride: one per time
  // element at the preset's 12 x 7 quadrature points), and the first Jacobian of a solve from
  // rest at about 7: fewer sampled points slowed the cold solves of the paper's bounds' corners,
  // more cost time without saving iterations.
  int tangent_samples = 12;
  int first_tangent_samples = 7;

  // --- Loads ---
  int tip_flap_samples = 36;  // azimuths for the wind-tunnel trim's first flap harmonic
  int steady_samples = 9;     // azimuths per blade for the trim's steady hub loads
  // Equilibrium passes recovering the modal accelerations for the hub loads: each cuts their
  // error about 1000 times. The output loads take 3; the trim's steady loads 1, whose error
  // (8e-7 deg of trim at the baseline) is some 200 times below what steady_samples leaves.
  int acceleration_passes = 3;
  int steady_acceleration_passes = 1;

  // --- Trim-wake coupling (free wake) ---
  // Converged when the induced inflow changes by less than this fraction of its peak between
  // couplings, on a wake solved to the rotor file's full tolerance.
  double wake_inflow_tolerance = 2e-3;
  // Trims inside the coupling (over the weight): their residual moves the circulation far less
  // than wake_inflow_tolerance; the last trim is then tightened to the evaluation's tolerance.
  double coupling_trim_tolerance = 1e-5;
  // The second attempt, after plain couplings cycle (a close vortex passage jumping between two
  // states): the circulation under-relaxed by this factor, for at most this many wake solves.
  double coupling_relaxation = 0.4;
  int max_relaxed_couplings = 20;
  // The first coupling's wake is solved for the uniform-inflow trim's circulation, a first guess,
  // and the second's for one that still moves by percents: to these multiples of the rotor
  // file's wake tolerance. The coupling converges only on a wake solved to the full tolerance.
  double first_coupling_looseness = 10.0;
  double second_coupling_looseness = 5.0;

  // The multiple of the rotor file's wake tolerance that coupling `coupling` (from 1) solves to.
  constexpr double wakeLooseness(int coupling) const {
    return coupling == 1   ? first_coupling_looseness
           : coupling == 2 ? second_coupling_looseness
                           : 1.0;
  }
};

inline constexpr EvaluationTuning kTuning{};

}  // namespace rotorstudio::aeroelastic
