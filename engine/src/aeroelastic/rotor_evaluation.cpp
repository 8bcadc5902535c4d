#include "rotorstudio/aeroelastic/rotor_evaluation.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "direct_evaluation.hpp"
#include "evaluation_tuning.hpp"
#include "inflow_coupling.hpp"
#include "initial_trim.hpp"
#include "rotorstudio/aero/compressibility.hpp"
#include "rotorstudio/aeroelastic/blade_airloads.hpp"
#include "rotorstudio/aeroelastic/blade_response_system.hpp"
#include "rotorstudio/aeroelastic/modal_blade.hpp"
#include "rotorstudio/inflow/momentum_inflow.hpp"
#include "rotorstudio/input_error.hpp"
#include "rotorstudio/loads/fixed_frame.hpp"
#include "rotorstudio/response/fet_solver.hpp"
#include "rotorstudio/structure/modes.hpp"
#include "rotorstudio/trim/propulsive_trim.hpp"

namespace rotorstudio::aeroelastic {

namespace {

// The trim state theta0, theta1c, theta1s, alpha_s, phi_s, T_tr. Propulsive trim solves for all
// six; wind-tunnel trim for the first three at the rotor file's shaft tilt; no trim (TrimKind::
// None) flies the rotor file's controls at its shaft tilt and solves for nothing.
using TrimVector = Eigen::Matrix<double, 6, 1>;

// Broyden's rank-one update of the linear map `a` (change ~ a step) by an observed step and the
// change it caused: a += (change - a step) step^T / |step|^2.
void broydenUpdate(Eigen::MatrixXd& a, const Eigen::VectorXd& change, const Eigen::VectorXd& step) {
  a += (change - a * step) * step.transpose() / step.squaredNorm();
}

OperatingPoint toOperatingPoint(const TrimVector& x) {
  return {x(0), x(1), x(2), x(3), x(4)};
}

// One periodic solve at a trim state and what the trim needs of it.
struct Solve {
  std::optional<response::PeriodicSolution> solution;
  loads::LoadVector steady{};
  loads::Harmonic tip_flap_1p;  // first harmonic of the tip flap displacement (wind tunnel)
  Eigen::VectorXd residual;     // the active trim equations
  double tolerance = 0.0;       // the FET tolerance the response was converged to
};

class Evaluator {
 public:
  Evaluator(const model::RotorSpec& rotor, const EvaluationOptions& options)
      : rotor_(rotor),
        blade_(rotor),
        basis_(structure::computeModes(blade_, rotor.analysis.modes, 1.0,
                                       structure::ModeSelection::WithoutAxial)),
        airloads_(rotor),
        modal_(std::make_shared<const ModalBlade>(blade_, basis_, airloads_.stations())),
        coupling_(makeInflowCoupling(rotor, options.pool)),
        trim_(rotor),
        fet_(fetOptions(rotor, options, false)),
        fet_warm_(fetOptions(rotor, options, true)),
        options_(options),
        budget_(options.budget) {
    if (rotor.analysis.azimuth_steps % rotor.blades != 0) {
      throw InputError("rotor", "analysis.azimuth_steps", "must be a multiple of the blade count");
    }
  }

  Evaluation run() {
    Evaluation out;
    const OperatingPoint start = detail::initialTrim(rotor_, trim_.weight(), trim_.drag(0.0));
    TrimVector x;
    x << start.theta0, start.theta1c, start.theta1s, start.shaft_tilt, 0.0, 0.0;
    if (!propulsive())
      x(3) = rotor_.flight.shaft_tilt;
    if (fixedControls()) {
      const model::FixedControls& c = rotor_.flight.controls;
      x.head<3>() << c.theta0, c.theta1c, c.theta1s;
    }
    const auto& warm = options_.warm_start;
    const bool use_warm = warm && warm->jacobian.rows() == unknowns() && warm->response &&
                          warm->response->size() == static_cast<Eigen::Index>(basis_.modes.size());
    Solve current;
    if (use_warm) {
      x = warm->trim;
      coupling_->resume(*warm, stateAt(x));
      current =
          solve(x, &*warm->response,
                loosenessFor(kTuning.starting_solve_tolerance, kTuning.starting_solve_tolerance));
    }
    if (!current.solution)
      current = startingSolve(x);
    if (!current.solution) {
      return fail(out, "the periodic response did not converge at the start");
    }
    if (propulsive() && !use_warm) {
      x(5) = -current.steady[loads::kMz] / rotor_.flight.tail_rotor_arm;
      current.residual = trimResidual(current, x);
    }

    Eigen::MatrixXd jacobian;
    if (use_warm) {
      jacobian = warm->jacobian;
      sensitivity_ = warm->response_sensitivity;
    } else if (!buildJacobian(x, current, jacobian)) {
      return fail(out, failure_);
    }
    // With the free wake the trims before the wake has converged only need to be as accurate as
    // the wake coupling: a residual of kTuning.coupling_trim_tolerance moves the circulation far
    // less than the coupling's inflow tolerance. The last trim is then tightened.
    const bool coupled = coupling_->coupled();
    trim(x, current, jacobian, out,
         coupled ? kTuning.coupling_trim_tolerance : options_.trim_tolerance);
    if (out.converged && coupled) {
      TrimHost host(*this, x, current, jacobian);
      coupling_->couple(host, out, failure_, options_.plain_wake_couplings);
      if (out.converged)
        trim(x, current, jacobian, out, options_.trim_tolerance);
    }
    finish(out, x, current);
    if (out.converged) {
      auto next = std::make_shared<EvaluationWarmStart>();
      next->trim = x;
      next->jacobian = jacobian;
      next->response = *current.solution;
      next->response_sensitivity = sensitivity_;
      coupling_->keep(*next);
      out.warm_start = std::move(next);
    }
    return out;
  }

  // Why the evaluation failed so far (empty while nothing failed).
  const std::string& failure() const { return failure_; }
  // The response iterations so far.
  int responseIterations() const { return budget_.iterations(); }
  // Whether a trim ran out of its iterations (EvaluationOptions::max_trim_iterations).
  bool trimExhausted() const { return trim_exhausted_; }
  // Whether the last periodic response solve failed (when the evaluation failed: because of it).
  bool responseFailed() const { return response_failed_; }

 private:
  // Newton on the trim equations from (x, current) with the Broyden-updated Jacobian to
  // max |residual| < tolerance; sets out.converged, adds to out.trim_iterations and leaves
  // failure_ when it does not converge.
  void trim(TrimVector& x, Solve& current, Eigen::MatrixXd& jacobian, Evaluation& out,
            double tolerance) {
    out.converged = trimmed(x, current, tolerance);
    if (!current.solution)
      return;
    for (int it = 1; it <= options_.max_trim_iterations && !out.converged; ++it) {
      ++out.trim_iterations;
      TrimVector dx = TrimVector::Zero();
      dx.head(unknowns()) = jacobian.partialPivLu().solve(-current.residual);
      if (!dx.allFinite()) {
        failure_ = "the trim Jacobian is singular";
        return;
      }
      // Limit the step of the controls and the shaft tilt to kTuning.max_angle_step; halve the step
      // if the response fails there. Not the roll: it enters the trim equations alone, not the
      // response (at the baseline its first step is 2.3 deg; limited with the others, the first
      // step fell 14 % short and the trim residual after it was 0.029 of the weight instead of
      // 0.0009).
      const double largest = dx.head<4>().cwiseAbs().maxCoeff();
      if (largest > kTuning.max_angle_step)
        dx *= kTuning.max_angle_step / largest;
      const double looseness =
          loosenessFor(kTuning.trim_forcing * current.residual.cwiseAbs().maxCoeff(),
                       kTuning.loosest_trim_solve);
      Solve next;
      for (int halving = 0; halving < 5; ++halving, dx *= 0.5) {
        const auto predicted = predictedResponse(*current.solution, dx);
        next = solve(x + dx, predicted ? &*predicted : &*current.solution, looseness);
        if (next.solution)
          break;
      }
      if (!next.solution) {
        failure_ += " (trim step " + std::to_string(it) + ", before it" +
                    trimDiagnosis(x, current, jacobian) + ")";
        return;
      }
      const Eigen::VectorXd step = dx.head(unknowns());
      broydenUpdate(jacobian, next.residual - current.residual, step);
      if (hasSensitivityFor(*current.solution)) {
        broydenUpdate(sensitivity_, nodalVector(*next.solution) - nodalVector(*current.solution),
                      step);
      }
      x += dx;
      current = std::move(next);
      out.converged = trimmed(x, current, tolerance);
      if (!current.solution)
        return;
    }
    if (!out.converged) {
      trim_exhausted_ = true;
      failure_ = "the trim did not converge in " + std::to_string(options_.max_trim_iterations) +
                 " iterations" + trimDiagnosis(x, current, jacobian);
    }
  }

  // Where a trim stopped (out of iterations, or before a step whose response failed), in the
  // user's terms: its largest residual (the equation and its size over the weight) at the
  // collective reached, and, when that is the thrust falling short while the trim Jacobian says
  // the thrust no longer grows with collective, that the rotor is beyond the thrust it can make
  // (stall), a physical limit, not a numerical stall.
  std::string trimDiagnosis(const TrimVector& x, const Solve& current,
                            const Eigen::MatrixXd& jacobian) const {
    if (current.residual.size() == 0)
      return {};
    static constexpr std::array<const char*, 6> kPropulsive = {
        "longitudinal force", "lateral force",   "vertical force",
        "rolling moment",     "pitching moment", "yawing moment"};
    static constexpr std::array<const char*, 3> kWindTunnel = {
        "thrust", "first cosine flap harmonic", "first sine flap harmonic"};
    Eigen::Index largest = 0;
    current.residual.cwiseAbs().maxCoeff(&largest);
    const auto k = static_cast<std::size_t>(largest);
    const Eigen::Index thrust = propulsive() ? 2 : 0;
    char text[240];
    std::snprintf(text, sizeof text,
                  ": largest residual the %s, %.3g of the weight, at theta0 %.1f deg",
                  propulsive() ? kPropulsive.at(k) : kWindTunnel.at(k), current.residual(largest),
                  x(0) * 180.0 / std::numbers::pi);
    std::string out = text;
    if (largest == thrust && current.residual(thrust) < 0.0 && jacobian(thrust, 0) <= 0.0)
      out +=
          " (the thrust no longer grows with collective: stall, beyond the thrust the rotor can "
          "make)";
    return out;
  }

  // Whether the trim residual of `current` is below `tolerance`. A response converged looser than
  // that tolerance (a trim step's, the solve from rest's) is first re-solved from itself at the
  // full FET tolerance; false, with `current` left without a solution and failure_ set, when
  // that solve fails.
  bool trimmed(const TrimVector& x, Solve& current, double tolerance) {
    const auto within = [&] {
      return current.residual.size() == 0 || current.residual.cwiseAbs().maxCoeff() < tolerance;
    };
    if (!within())
      return false;
    if (current.tolerance > tolerance)
      current = solve(x, &*current.solution);
    return current.solution && within();
  }

  // The bound circulation of the reference blade on the wake's azimuth grid, and the height of
  // its lifting line there (the elastic axis in shaft axes: x sin(beta_p) + w cos(beta_p)).
  inflow::CirculationGrid circulationOf(const TrimVector& x,
                                        const response::PeriodicSolution& solution, int steps) {
    const inflow::InflowModel& inflow = coupling_->inflow();
    BladeResponseSystem system(blade_, modal_, airloads_, inflow, toOperatingPoint(x),
                               rotor_.flight.advance_ratio);
    system.beginIteration(solution.sample(memoryTrajectoryPoints(steps)));
    inflow::CirculationGrid grid;
    grid.x = airloads_.stations();
    grid.gamma.resize(static_cast<Eigen::Index>(grid.x.size()), steps);
    grid.height.resizeLike(grid.gamma);
    grid.induced.resizeLike(grid.gamma);
    grid.sensitivity.resizeLike(grid.gamma);
    const double cb = std::cos(rotor_.precone), sb = std::sin(rotor_.precone);
    const double mu = rotor_.flight.advance_ratio;
    const double slope = 0.5 * rotor_.chord_over_radius * rotor_.airfoil.lift_slope;
    const auto points = solution.sample(steps);
    for (int k = 0; k < steps; ++k) {
      const auto& point = points[static_cast<std::size_t>(k)];
      grid.psi.push_back(point.psi);
      const auto sections = system.airloadsAt(point);
      const Eigen::VectorXd q = system.bladeState(point).q;
      for (std::size_t j = 0; j < sections.size(); ++j) {
        const auto row = static_cast<Eigen::Index>(j);
        const double xj = grid.x[j];
        grid.gamma(row, k) = sections[j].circulation;
        grid.height(row, k) = xj * sb + blade_.displacementAt(q, xj).w * cb;
        // What the section saw and d Gamma / d lambda_i of attached flow, (c a / 2) PG(M)
        // d(U alpha)/d lambda = -(c a / 2) PG(M) u_t |u_t| / (u_t^2 + lambda^2) with the rigid
        // blade's u_t (the sign turns in reverse flow, where Gamma = F / u_t grows with lambda).
        // Only the speed of the near wake's implicit step depends on it (WakeInfluence).
        const double lambda = inflow.lambda(xj, point.psi);
        const double ut = xj + mu * std::sin(point.psi);
        grid.induced(row, k) = inflow.inducedLambda(xj, point.psi);
        grid.sensitivity(row, k) = -slope * aero::prandtlGlauertFactor(sections[j].mach) * ut *
                                   std::abs(ut) / (ut * ut + lambda * lambda);
      }
    }
    return grid;
  }

  // The points of the trajectory on which the unsteady memory of a converged solution is marched
  // for results at `steps` equal azimuth steps: a multiple of them (so that the results' azimuths
  // are on it) and at least as many as the FET's quadrature points, on which the solution's own
  // memory was marched. Four per output step (engine 0.3.6) moved the baseline's 4/rev loads by
  // at most 0.04 % against this (CHANGELOG.md, 0.3.7).
  int memoryTrajectoryPoints(int steps) const {
    const response::FetOptions& fet = fet_.options();
    const int solver_points = fet.elements * fet.quadraturePoints();
    return steps * std::max(1, (solver_points + steps - 1) / steps);
  }

  static response::FetOptions fetOptions(const model::RotorSpec& rotor,
                                         const EvaluationOptions& options, bool warm) {
    response::FetOptions o = options.fet;
    o.jacobian_interval = std::max(o.jacobian_interval, warm ? kTuning.warm_jacobian_interval
                                                             : kTuning.cold_jacobian_interval);
    o.elements = rotor.analysis.time_elements;
    o.order = rotor.analysis.time_order;
    o.tangent_stride =
        std::max(o.tangent_stride, o.elements * o.quadraturePoints() / kTuning.tangent_samples);
    if (!warm) {
      o.first_jacobian_tangent_stride =
          std::max(o.first_jacobian_tangent_stride,
                   o.elements * o.quadraturePoints() / kTuning.first_tangent_samples);
    }
    o.estimated_stop = true;  // saves most solves their last residual assembly
    // and the memory march on the returned iterate: the trim's steady hub loads then see the
    // memory one correction behind (the stop put it below (1 - theta) / theta times the
    // solve's tolerance); the baseline's loads move by about 1e-9 (CHANGELOG.md, 0.3.5).
    o.march_returned_solution = false;
    // From rest: the first Jacobian without the memory tangents (the cold baseline solve takes
    // its 6 corrections either way; CHANGELOG.md, 0.3.6).
    o.first_jacobian_memory_tangents = warm;
    return o;
  }

  // The inflow at trim state x for a response solve (InflowCoupling::update: the thrust the trim
  // state requires; the free wake's frozen geometry once solved).
  void updateInflow(const TrimVector& x) { coupling_->update(stateAt(x)); }

  StateAt stateAt(const TrimVector& x) const {
    return [this, x](const inflow::CirculationGrid* circulation) {
      return inflowState(x, circulation);
    };
  }

  inflow::InflowState inflowState(const TrimVector& x,
                                  const inflow::CirculationGrid* circulation) const {
    inflow::InflowState state;
    const double thrust = propulsive() ? trim_.requiredThrust(toOperatingPoint(x)) : trim_.weight();
    state.ct = thrust / trim::coefficientScale(rotor_);
    state.mu = rotor_.flight.advance_ratio;
    state.shaft_tilt = x(3);
    state.blades = rotor_.blades;
    if (circulation)
      state.circulation = *circulation;
    return state;
  }

  // The first periodic solve, from rest, to kTuning.starting_solve_tolerance. If Newton fails from
  // p = 0 (a soft blade far from its loaded shape), the controls are ramped up from a quarter of
  // their values, each stage warm-starting the next (a continuation in the blade loading).
  Solve startingSolve(const TrimVector& x) {
    const double looseness =
        loosenessFor(kTuning.starting_solve_tolerance, kTuning.starting_solve_tolerance);
    Solve s = solve(x, nullptr, looseness);
    if (s.solution)
      return s;
    std::optional<response::PeriodicSolution> previous;
    for (const double fraction : {0.25, 0.5, 0.75, 1.0}) {
      TrimVector stage = x;
      stage.head<3>() *= fraction;
      s = solve(stage, previous ? &*previous : nullptr, looseness);
      if (!s.solution)
        return s;
      previous = *s.solution;
    }
    return s;
  }

  bool propulsive() const { return rotor_.flight.trim == model::TrimKind::Propulsive; }
  bool fixedControls() const { return rotor_.flight.trim == model::TrimKind::None; }
  Eigen::Index unknowns() const { return propulsive() ? 6 : fixedControls() ? 0 : 3; }

  // Propulsive: the six vehicle equilibrium equations over the weight. Wind tunnel: the thrust
  // error over the target and the tip-path-plane tilt (first-harmonic tip flap, rad). No trim:
  // none.
  Eigen::VectorXd trimResidual(const Solve& s, const TrimVector& x) const {
    if (fixedControls())
      return Eigen::VectorXd(0);
    if (propulsive()) {
      const auto e = trim_.residual(s.steady, toOperatingPoint(x), x(5));
      return Eigen::Map<const Eigen::VectorXd>(e.data(), 6);
    }
    Eigen::VectorXd e(3);
    e << s.steady[loads::kFz] / trim_.weight() - 1.0, s.tip_flap_1p.cos, s.tip_flap_1p.sin;
    return e;
  }

  // The factor on the FET tolerances that converges a response to `wanted` (relative change),
  // at most to `loosest` and never tighter than the FET options ask.
  double loosenessFor(double wanted, double loosest) const {
    const double tight = fet_warm_.options().tolerance;
    return std::clamp(wanted, tight, std::max(tight, loosest)) / tight;
  }

  // The periodic response at trim state x, warm-started from `warm` when given (else from rest,
  // leaving its last Jacobian in the cache for the warm solves that follow), with the FET
  // tolerances times `looseness`.
  Solve solve(const TrimVector& x, const response::PeriodicResponse* warm, double looseness = 1.0) {
    ++solves_;
    updateInflow(x);
    BladeResponseSystem system(blade_, modal_, airloads_, coupling_->inflow(), toOperatingPoint(x),
                               rotor_.flight.advance_ratio);
    system.setIterationHook([this] { budget_.charge(); });
    Solve s;
    // A warm start is close to the solution: modified Newton (the Jacobian is rebuilt only when
    // convergence slows) saves most of the tangent evaluations; a cold start rebuilds it every
    // kTuning.cold_jacobian_interval iterations.
    if (!warm)
      jacobian_cache_.valid = false;
    response::PeriodicSolution solution =
        warm ? fet_warm_.solve(system, warm, &jacobian_cache_, looseness)
             : fet_.solve(system, nullptr, &jacobian_cache_, looseness);
    report_ = solution.report();
    response_failed_ = !report_.converged;
    if (!report_.converged) {
      failure_ = "periodic response: " + report_.reason;
      return s;
    }
    s.steady = steadyHubLoads(system, solution);
    if (rotor_.flight.trim == model::TrimKind::WindTunnel)
      s.tip_flap_1p = tipFlapHarmonic(system, solution);
    s.residual = trimResidual(s, x);
    s.tolerance = looseness * fet_warm_.options().tolerance;
    s.solution = std::move(solution);
    return s;
  }

  std::vector<loads::LoadVector> hubLoads(const BladeResponseSystem& system,
                                          const response::PeriodicResponse& solution, int samples,
                                          int passes) const {
    std::vector<loads::LoadVector> rotating;
    for (const auto& point : solution.sample(samples)) {
      rotating.push_back(system.equilibriumRootLoads(point, passes));
    }
    return loads::fixedFrameLoads(rotating, rotor_.blades);
  }

  loads::Harmonic tipFlapHarmonic(const BladeResponseSystem& system,
                                  const response::PeriodicResponse& solution) const {
    std::vector<double> flap;
    for (const auto& point : solution.sample(kTuning.tip_flap_samples)) {
      flap.push_back(blade_.displacementAt(system.bladeState(point).q, 1.0).w);
    }
    return loads::harmonic(flap, 1);
  }

  loads::LoadVector steadyHubLoads(const BladeResponseSystem& system,
                                   const response::PeriodicResponse& solution) const {
    loads::LoadVector mean{};
    // The means need far fewer azimuths than the Nb/rev content: with N samples only the N-th
    // and higher harmonics of the rotating loads alias into them.
    const auto fixed = hubLoads(system, solution, kTuning.steady_samples * rotor_.blades,
                                kTuning.steady_acceleration_passes);
    for (const auto& l : fixed) {
      for (std::size_t i = 0; i < 6; ++i)
        mean[i] += l[i] / static_cast<double>(fixed.size());
    }
    return mean;
  }

  // Columns by finite differences: controls and shaft tilt need a response solve each; the
  // roll and the tail-rotor thrust enter the trim equations alone.
  bool buildJacobian(const TrimVector& x, const Solve& base, Eigen::MatrixXd& j) {
    const double steps[6] = {1e-4, 1e-4, 1e-4, 1e-4, 1e-4, 1e-4 * trim_.weight()};
    j.resize(unknowns(), unknowns());
    const Eigen::Index nodal_size = base.solution->nodalValues().size();
    sensitivity_ = Eigen::MatrixXd::Zero(nodal_size, unknowns());
    for (Eigen::Index c = 0; c < unknowns(); ++c) {
      TrimVector xp = x;
      xp(c) += steps[c];
      if (c < 4) {
        const Solve s =
            solve(xp, &*base.solution, loosenessFor(kTuning.jacobian_column_tolerance, 1.0));
        if (!s.solution)
          return false;
        j.col(c) = (s.residual - base.residual) / steps[c];
        sensitivity_.col(c) = (nodalVector(*s.solution) - nodalVector(*base.solution)) / steps[c];
      } else {
        j.col(c) = (trimResidual(base, xp) - base.residual) / steps[c];
      }
    }
    return true;
  }

  static Eigen::Map<const Eigen::VectorXd> nodalVector(const response::PeriodicSolution& s) {
    return {s.nodalValues().data(), s.nodalValues().size()};
  }

  // Whether the response sensitivity applies to responses like `s` (the same mesh and modes).
  bool hasSensitivityFor(const response::PeriodicSolution& s) const {
    return sensitivity_.cols() == unknowns() && sensitivity_.rows() == s.nodalValues().size();
  }

  // The response at the trim state moved by dx, predicted from `from` by the response
  // sensitivity (none while there is no sensitivity).
  std::optional<response::PeriodicSolution> predictedResponse(
      const response::PeriodicSolution& from, const TrimVector& dx) const {
    if (!hasSensitivityFor(from))
      return std::nullopt;
    Eigen::MatrixXd nodal = from.nodalValues();
    Eigen::Map<Eigen::VectorXd>(nodal.data(), nodal.size()) += sensitivity_ * dx.head(unknowns());
    return response::PeriodicSolution(from.elements(), from.order(), std::move(nodal));
  }

  Evaluation& fail(Evaluation& out, const std::string& why) {
    out.converged = false;
    out.failure = why;
    out.response = report_;
    out.response_solves = solves_;
    return out;
  }

  BladeStability stability(const BladeResponseSystem& system,
                           const response::PeriodicSolution& solution) const {
    BladeStability result;
    for (const auto& mode : basis_.modes)
      result.kinds.push_back(mode.kind);
    try {
      result.floquet = response::floquetStability(system, solution);
    } catch (const std::runtime_error& e) {
      result.failure = e.what();
    }
    return result;
  }

  void finish(Evaluation& out, const TrimVector& x, const Solve& s) {
    updateInflow(x);
    out.failure = out.converged ? "" : failure_;
    out.response_solves = solves_;
    out.response = report_;
    const OperatingPoint op = toOperatingPoint(x);
    BladeResponseSystem system(blade_, modal_, airloads_, coupling_->inflow(), op,
                               rotor_.flight.advance_ratio);
    const auto& solution = *s.solution;
    // The unsteady memory of the converged solution, on a trajectory through the output azimuths
    // (memoryTrajectoryPoints).
    system.beginIteration(solution.sample(memoryTrajectoryPoints(rotor_.analysis.azimuth_steps)));
    const int n = rotor_.analysis.azimuth_steps;
    if (options_.stability && out.converged)
      out.stability = stability(system, solution);
    out.hub_loads = hubLoads(system, solution, n, kTuning.acceleration_passes);
    try {
      out.vibratory = loads::vibratoryLoads(out.hub_loads, rotor_.blades);
    } catch (const std::exception& e) {
      out.converged = false;
      out.failure = e.what();
    }
    const double kappa = trim::coefficientScale(rotor_);
    out.trim.controls = op;
    out.trim.tail_thrust = x(5);
    out.trim.ct = s.steady[loads::kFz] / kappa;
    for (Eigen::Index i = 0; i < s.residual.size(); ++i) {
      out.trim.residual[static_cast<std::size_t>(i)] = s.residual(i);
    }

    double induced_power = 0.0, lambda_i_sum = 0.0;
    std::size_t lambda_i_count = 0;
    SectionalAirloads& airloads = out.airloads;
    const auto stations = static_cast<Eigen::Index>(airloads_.stations().size());
    if (options_.keep_airloads) {
      airloads.r = airloads_.stations();
      for (Eigen::MatrixXd* m : {&airloads.alpha, &airloads.mach, &airloads.cl, &airloads.cd,
                                 &airloads.cm, &airloads.lambda})
        m->resize(stations, n);
    }
    for (const auto& point : solution.sample(n)) {
      const BladeState state = system.bladeState(point);
      const auto tip = blade_.displacementAt(state.q, 1.0);
      out.psi.push_back(point.psi);
      out.tip_flap.push_back(tip.w);
      out.tip_lag.push_back(tip.v);
      out.tip_torsion.push_back(tip.phi);
      const auto sections = system.airloadsAt(point);
      const auto k = static_cast<Eigen::Index>(out.psi.size() - 1);
      for (std::size_t j = 0; j < sections.size(); ++j) {
        const double xj = airloads_.stations()[j];
        const double li = coupling_->inflow().inducedLambda(xj, point.psi);
        induced_power += airloads_.weights()[j] * sections[j].out_of_plane * li;
        lambda_i_sum += li;
        ++lambda_i_count;
        if (options_.keep_airloads) {
          const auto row = static_cast<Eigen::Index>(j);
          airloads.alpha(row, k) = sections[j].alpha;
          airloads.mach(row, k) = sections[j].mach;
          airloads.cl(row, k) = sections[j].coefficients.cl;
          airloads.cd(row, k) = sections[j].coefficients.cd;
          airloads.cm(row, k) = sections[j].coefficients.cm;
          airloads.lambda(row, k) = coupling_->inflow().lambda(xj, point.psi);
        }
      }
    }
    out.trim.beta0 = rotor_.precone + loads::mean(out.tip_flap);
    const auto b1 = loads::harmonic(out.tip_flap, 1);
    out.trim.beta1c = b1.cos;
    out.trim.beta1s = b1.sin;

    out.inflow.model = model::nameOf(rotor_.analysis.inflow);
    coupling_->summarize(out, stateAt(x), airloads_);
    out.inflow.mean_lambda_i = lambda_i_sum / static_cast<double>(lambda_i_count);

    auto& p = out.performance;
    p.ct = out.trim.ct;
    p.cq = std::abs(s.steady[loads::kMz]) / kappa;
    p.cp = p.cq;  // power = torque x Omega, Omega = 1 in model units
    p.cp_induced = rotor_.blades * induced_power / static_cast<double>(n) / kappa;
    const double mu = rotor_.flight.advance_ratio;
    const inflow::MomentumSolution momentum = inflow::solveMomentumInflow(p.ct, mu, op.shaft_tilt);
    const double lambda = momentum.lambda;
    if (out.wake.used)
      out.wake.momentum_lambda_i = momentum.induced_lambda;
    const double ideal = p.ct * p.ct / (2.0 * std::sqrt(mu * mu + lambda * lambda));
    p.induced_power_factor = ideal > 0.0 ? p.cp_induced / ideal : 0.0;
  }

  // The evaluation as the inflow coupling sees it (InflowCoupling::couple): run()'s trim state,
  // response and trim Jacobian, re-trimmed to the coupling's tolerance.
  class TrimHost final : public CouplingHost {
   public:
    TrimHost(Evaluator& e, TrimVector& x, Solve& current, Eigen::MatrixXd& jacobian)
        : e_(e), x_(x), current_(current), jacobian_(jacobian) {}
    StateAt stateAtTrim() const override { return e_.stateAt(x_); }
    inflow::CirculationGrid circulation(int steps) override {
      return e_.circulationOf(x_, *current_.solution, steps);
    }
    bool retrim(Evaluation& out) override {
      current_ = e_.solve(x_, &*current_.solution);
      if (!current_.solution) {
        out.converged = false;
        return false;
      }
      e_.trim(x_, current_, jacobian_, out, kTuning.coupling_trim_tolerance);
      return out.converged;
    }
    void saveTrim() override {
      saved_x_ = x_;
      saved_current_ = current_;
      saved_jacobian_ = jacobian_;
    }
    void restoreTrim() override {
      x_ = saved_x_;
      current_ = saved_current_;
      jacobian_ = saved_jacobian_;
    }

   private:
    Evaluator& e_;
    TrimVector& x_;
    Solve& current_;
    Eigen::MatrixXd& jacobian_;
    TrimVector saved_x_;
    Solve saved_current_;
    Eigen::MatrixXd saved_jacobian_;
  };

  const model::RotorSpec& rotor_;
  structure::BladeModel blade_;
  structure::ModalBasis basis_;
  BladeAirloads airloads_;
  std::shared_ptr<const ModalBlade> modal_;   // shared by every response system of the evaluation
  std::unique_ptr<InflowCoupling> coupling_;  // the inflow model and its coupling to the blade
  trim::PropulsiveTrim trim_;
  response::FetSolver fet_, fet_warm_;
  response::FetJacobianCache jacobian_cache_;  // shared by the warm-started solves
  Eigen::MatrixXd sensitivity_;                // d(FET nodal values)/d(trim state), by columns
  EvaluationOptions options_;
  BudgetMeter budget_;  // charged once per FET iteration of solve()
  response::SolverReport report_;
  std::string failure_;
  bool trim_exhausted_ = false;
  bool response_failed_ = false;
  int solves_ = 0;
};

}  // namespace

namespace detail {

DirectEvaluation evaluateDirect(const model::RotorSpec& rotor, const EvaluationOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  Evaluator evaluator(rotor, options);
  Evaluation out;
  try {
    out = evaluator.run();
  } catch (const InputError&) {
    throw;  // settings the evaluation cannot honour: the caller's error
  } catch (const BudgetSpent& e) {
    out = Evaluation{};
    out.over_budget = true;
    out.failure = e.what();
  } catch (const std::runtime_error& e) {
    // A numerical failure deep inside (a non-finite state the iterations ran into): the design
    // did not converge, it is not an error of the program (the contract in the header).
    out = Evaluation{};
    out.failure = evaluator.failure().empty() ? std::string("numerical failure: ") + e.what()
                                              : evaluator.failure() + " (then " + e.what() + ")";
  }
  out.response_iterations = evaluator.responseIterations();
  out.wall_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  const bool trim_exhausted = !out.converged && evaluator.trimExhausted();
  const bool response_failed =
      !out.converged && !out.over_budget && !trim_exhausted && evaluator.responseFailed();
  return {std::move(out), trim_exhausted, response_failed};
}

}  // namespace detail

}  // namespace rotorstudio::aeroelastic
