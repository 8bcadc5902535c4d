#pragma once
// The full aeroelastic evaluation (docs/model.md sections 3-8): rotor (with its design applied) and
// flight condition in; trimmed periodic blade response, hub loads and vibration objectives out.
// This is the function the optimizer calls for every candidate.
//
// Free wake: the trim converges first with uniform momentum inflow, then the wake is solved for
// the trimmed bound circulation and the trim redone with that inflow frozen, until the induced
// inflow changes by less than 0.2 % of its peak between two such couplings (docs/model.md section
// 6). Loop: the inflow model is updated from the current thrust and shaft tilt; the periodic
// response is solved by finite elements in time (warm-started from the previous one); the
// steady hub loads enter the trim equations; Newton on the trim unknowns with a
// finite-difference Jacobian built once and Broyden-updated after that. Converged when the trim
// residual (trim equations over the weight) is below the tolerance with the inflow consistent.
// A trim that runs out of iterations is retried by a continuation in the blade's stiffness from
// a tenth of it (docs/model.md section 7, "Continuation in stiffness"), within the same budget.
#include <Eigen/Core>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rotorstudio/aeroelastic/evaluation_budget.hpp"
#include "rotorstudio/aeroelastic/operating_point.hpp"
#include "rotorstudio/inflow/free_wake.hpp"
#include "rotorstudio/loads/vibratory_loads.hpp"
#include "rotorstudio/model/rotor_spec.hpp"
#include "rotorstudio/response/fet_options.hpp"
#include "rotorstudio/response/floquet_stability.hpp"
#include "rotorstudio/response/periodic_solution.hpp"
#include "rotorstudio/response/solver_report.hpp"
#include "rotorstudio/structure/modes.hpp"

namespace rotorstudio::aeroelastic {

// What a converged evaluation leaves for the next one of a nearby design with the same model
// (an optimizer's next candidate): the trim state, the trim Jacobian, the periodic response and
// its sensitivity to the trim state. An evaluation given one starts from that trim with that
// Jacobian (no finite-difference Jacobian), warm-starts its first response solve and predicts
// the response of each trim step by the sensitivity.
struct EvaluationWarmStart {
  Eigen::Matrix<double, 6, 1> trim;  // theta0, theta1c, theta1s, alpha_s, phi_s, T_tr
  Eigen::MatrixXd jacobian;          // of the active trim equations
  std::optional<response::PeriodicSolution> response;
  // d(FET nodal values, column-major)/d(active trim unknowns); empty when unknown.
  Eigen::MatrixXd response_sensitivity;
  // Free wake only (null and empty otherwise): the last coupling's wake solution and the
  // circulation it was solved for. An evaluation with the free wake on the same wake grid starts
  // its trim on that wake's inflow, solves its first wake from that geometry and counts that
  // inflow as the first coupling's (docs/free_wake.md, "Warm start").
  std::shared_ptr<const inflow::FreeWakeSolution> wake;
  std::optional<inflow::CirculationGrid> circulation;
};

struct EvaluationOptions {
  int max_trim_iterations = 40;
  double trim_tolerance = 1e-8;  // max |trim residual| / weight
  // Elements and order come from the rotor's analysis settings; the evaluation also sets the
  // modified-Newton and stopping options of its solves (rotor_evaluation.cpp, fetOptions).
  response::FetOptions fet;
  std::shared_ptr<const EvaluationWarmStart> warm_start;  // optional
  // Threads for the free wake's Biot-Savart sums (not owned, must outlive the call; null: the
  // calling thread). Results do not depend on it. The study runner leaves it null and evaluates
  // candidates in parallel instead.
  numerics::ThreadPool* pool = nullptr;
  // Free wake: the plain trim-wake couplings at most before the second attempt, with the
  // circulation under-relaxed (inflow_coupling.cpp, FreeWakeCoupling). The first plain coupling
  // cannot converge (the change is measured from the second), so below 2 the second attempt
  // always runs.
  int plain_wake_couplings = 10;
  // Keep the sectional airloads of the converged solution (Evaluation::airloads); off by default,
  // since an optimizer's cache holds thousands of evaluations.
  bool keep_airloads = false;
  // Analyse the stability of the converged periodic response (Evaluation::stability; Floquet,
  // response/floquet_stability.hpp); off by default: about 0.5 s at the shipped rotor, ten times
  // its evaluation.
  bool stability = false;
  // Caps on the evaluation's response iterations and wall-clock time, and a stop that cancels it
  // (evaluation_budget.hpp; none by default). A spent budget is a failed evaluation
  // (Evaluation::over_budget); a requested stop throws EvaluationCancelled.
  EvaluationBudget budget;
};

// Sectional airloads of the reference blade at the evaluation's output azimuths (Evaluation::psi)
// and its airload stations, for comparison with test data: value(j, k) at r[j], psi[k].
struct SectionalAirloads {
  std::vector<double> r;       // r/R of the airload stations
  Eigen::MatrixXd alpha;       // airfoil angle of attack, rad
  Eigen::MatrixXd mach;        // local Mach number
  Eigen::MatrixXd cl, cd, cm;  // section coefficients (cm about the quarter chord)
  Eigen::MatrixXd lambda;      // total inflow ratio, positive down (shaft axes)
  bool empty() const { return r.empty(); }
};

struct TrimSummary {
  OperatingPoint controls;
  double tail_thrust = 0.0;                        // model units
  double ct = 0.0;                                 // rotor thrust coefficient (shaft axes)
  double beta0 = 0.0, beta1c = 0.0, beta1s = 0.0;  // tip flap angle harmonics, incl. precone
  std::array<double, 6> residual{};                // trim equations over the weight
};

struct InflowSummary {
  std::string model;
  double lambda0 = 0.0;  // mean induced inflow of the momentum solution
  double kx = 0.0, ky = 0.0;
  double mean_lambda_i = 0.0;  // disk average of lambda_i over the aerodynamic grid
};

struct Performance {
  double ct = 0.0, cq = 0.0, cp = 0.0, cp_induced = 0.0;
  double induced_power_factor = 0.0;  // cp_induced / (ct lambda_ideal)
};

// The free wake's part of an evaluation (inflow "free_wake" only).
struct WakeSummary {
  bool used = false;
  int couplings = 0;           // wake solves, each followed by a re-trim
  int iterations = 0;          // relaxation iterations of the last wake solve
  double rms_change = 0.0;     // RMS marker change of the last relaxation iteration, R
  double inflow_change = 0.0;  // max |d lambda_i| / max |lambda_i| between the last couplings
  // The time-mean induced inflow over the disk midway between the blades
  // (FreeWake::meanInflowBetweenBlades), and momentum theory's (Glauert's) lambda_i at the
  // trimmed thrust and shaft tilt: the wake's mass flux against the momentum estimate.
  double disk_mean_lambda_i = 0.0;
  double momentum_lambda_i = 0.0;
  inflow::TipVortexGeometry geometry;  // the converged tip vortex of the reference blade
};

// The Floquet analysis of the trimmed blade's periodic response (response/floquet_stability.hpp),
// its modes named by the kind of the blade mode that dominates each (FloquetMode::dominant_mode
// indexes `kinds`, the response's modal basis), or why it could not be made (failure; the
// evaluation itself still converged).
struct BladeStability {
  response::FloquetResult floquet;
  std::vector<structure::ModeKind> kinds;
  std::string failure;
};

struct Evaluation {
  bool converged = false;
  std::string failure;  // why not, when not converged
  int trim_iterations = 0;
  int response_solves = 0;
  // FET iterations over all its response solves (the count EvaluationBudget caps).
  int response_iterations = 0;
  bool over_budget = false;  // failed because EvaluationOptions::budget was spent
  double wall_ms = 0.0;
  TrimSummary trim;
  InflowSummary inflow;
  WakeSummary wake;
  Performance performance;
  loads::VibratoryLoads vibratory;
  std::vector<double> psi;                             // rad, azimuth_steps equally spaced
  std::vector<loads::LoadVector> hub_loads;            // fixed frame, model units
  std::vector<double> tip_flap, tip_lag, tip_torsion;  // w/R, v/R, phi (rad) at the tip
  SectionalAirloads airloads;  // with EvaluationOptions::keep_airloads, else empty
  // With EvaluationOptions::stability and a converged evaluation: the Floquet analysis of the
  // blade's periodic response at the trim.
  std::optional<BladeStability> stability;
  response::SolverReport response;                        // the last periodic solve
  std::shared_ptr<const EvaluationWarmStart> warm_start;  // set when converged
};

// Evaluates the rotor as given (design already applied). Never throws for a computation that
// does not converge or runs out of its budget (converged = false, failure set, no NaN in the
// result); throws InputError for settings it cannot honour (for example an inflow model not
// available) and EvaluationCancelled when the budget's stop is requested during it.
Evaluation evaluateRotor(const model::RotorSpec& rotor, const EvaluationOptions& options = {});

}  // namespace rotorstudio::aeroelastic
