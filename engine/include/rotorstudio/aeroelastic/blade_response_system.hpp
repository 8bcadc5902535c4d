#pragma once
// BladeResponseSystem: the blade's periodic aeroelastic equations in modal coordinates
// (docs/model.md sections 3-5), the ModalSystem the response solvers work on.
//
// The FE state is q = q_s + Phi p (q_s the static equilibrium under rotation the modes were
// computed about, Phi the mass-normalised modes), and the modal residual is
//   r(p, p', p'', psi) = Phi^T [ S(q, q', q''; theta(psi)) - F_aero(q, q', psi) ],
// S the nonlinear elastic and inertial force of the beam model (blade_model.hpp) and F_aero the
// generalised quasi-steady airloads at the aerodynamic stations (blade_airloads.hpp). Its
// constant linear part is M = I, C = Phi^T G(q_s) Phi + diag(2 zeta omega_k), K = Phi^T K(q_s) Phi
// (zeta the rotor's analysis.structural_damping); these and the other design-fixed parts are a
// ModalBlade (modal_blade.hpp), which the systems of one evaluation share.
// Axial condensation: the bending modes carry no foreshortening, so with the axial DOFs frozen the
// moderate-deflection strain u' + (v'^2 + w'^2)/2 would stretch the blade and stiffen it
// artificially (EA w'^2). The axial DOFs are therefore condensed quasi-statically: for each
// state, q = q_s + Phi p + E a(p) with a such that the axial equations S_u(q, 0, 0) = 0 hold
// (exact in one solve, S_u being linear in u), and their rates from the same equations
// differentiated along the trajectory (structure::ReducedAxialForce, BladeModel::axialForceRates
// on q_s + Phi p precomputed in p; dq/dp = T = Phi + E a'). Axial
// inertia of the correction and the Coriolis force on it are neglected (their ratio to the
// centrifugal force is about 1 %). Unsteady aerodynamics: beginIteration() marches every station's
// indicial state around the revolution along the solver's trajectory, in kMemorySubsteps
// sub-steps between its points with the station motion interpolated by cubic Hermite polynomials,
// once, and closes it into the periodic memory of that trajectory
// (closeRevolution: the memory variables are linear recursions, so the periodic state follows
// from one revolution exactly) and keeps it at each trajectory azimuth; residual() then uses the
// memory interpolated at its azimuth with the current angle of attack. At convergence the memory is
// that of the periodic solution itself. A solver that never calls beginIteration (time marching)
// sees quasi-steady airloads. Tangents: the structural and inertial parts are exact (Phi^T K T,
// Phi^T C T, Phi^T M T by automatic differentiation at the point); the aerodynamic part by forward
// differences in the modal coordinates at that point alone (airloads are local in psi).
#include <Eigen/Core>
#include <Eigen/LU>

#include <array>
#include <functional>
#include <memory>
#include <vector>

#include "rotorstudio/aeroelastic/blade_airloads.hpp"
#include "rotorstudio/aeroelastic/modal_blade.hpp"
#include "rotorstudio/aeroelastic/operating_point.hpp"
#include "rotorstudio/inflow/inflow_model.hpp"
#include "rotorstudio/loads/load_vector.hpp"
#include "rotorstudio/response/modal_system.hpp"
#include "rotorstudio/structure/blade_model.hpp"
#include "rotorstudio/structure/modes.hpp"

namespace rotorstudio::aeroelastic {

// The FE state of the blade at one azimuth.
struct BladeState {
  double psi = 0.0;
  Eigen::VectorXd q, qd, qdd;
};

class BladeResponseSystem final : public response::ModalSystem {
 public:
  // Keeps references to blade, airloads and inflow: they must outlive the system. The first form
  // builds its own ModalBlade from the basis; the second shares one built for this blade and
  // these airloads' stations (std::invalid_argument when it does not fit them).
  BladeResponseSystem(const structure::BladeModel& blade, const structure::ModalBasis& basis,
                      const BladeAirloads& airloads, const inflow::InflowModel& inflow,
                      const OperatingPoint& op, double mu);
  BladeResponseSystem(const structure::BladeModel& blade, std::shared_ptr<const ModalBlade> modal,
                      const BladeAirloads& airloads, const inflow::InflowModel& inflow,
                      const OperatingPoint& op, double mu);

  Eigen::Index size() const override { return modal_->phi.cols(); }
  const Eigen::MatrixXd& mass() const override { return modal_->mass; }
  const Eigen::MatrixXd& damping() const override { return modal_->damping; }
  const Eigen::MatrixXd& stiffness() const override { return modal_->stiffness; }
  response::ModalResidual residual(const response::ModalPoint& point, bool tangents) const override;
  void beginIteration(const std::vector<response::ModalPoint>& trajectory) override;
  response::MemoryLinearisation memoryLinearisation(
      const std::vector<response::ModalPoint>& trajectory) const override;

  BladeState bladeState(const response::ModalPoint& point) const;
  // Root loads of the blade on the hub by force summation (airloads minus inertial loads over
  // the span), in the rotating hub-plane frame [radial, tangential (direction of rotation),
  // vertical], forces and moments about the hub centre, model units.
  loads::LoadVector rootLoads(const response::ModalPoint& point) const;
  // rootLoads at the point with p'' recovered from the modal equations: `passes` times
  // p'' <- p'' - M^-1 r(p, p', p''). The C0 time elements give p'' only to order r - 1 and
  // discontinuous between elements, while force summation needs accelerations accurate enough
  // for the small Nb/rev residue of large rotating loads; each pass cuts the error of p'' about
  // 1000 times (r depends on p'' weakly beyond M p''). The airloads, which do not depend on p'',
  // are evaluated once for the passes and the loads.
  loads::LoadVector equilibriumRootLoads(response::ModalPoint point, int passes) const;
  // The section loads at every aerodynamic station.
  std::vector<aero::SectionLoads> airloadsAt(const response::ModalPoint& point) const;

  const OperatingPoint& operatingPoint() const { return op_; }
  double advanceRatio() const { return mu_; }

  // Called at the start of every beginIteration (once per FET iteration), before anything else;
  // what it throws propagates (an evaluation's budget, EvaluationBudget). Empty: none.
  void setIterationHook(std::function<void()> hook) { iteration_hook_ = std::move(hook); }

 private:
  // Sub-steps of the memory march between two trajectory points: the section flow (free stream,
  // pitch, inflow) is evaluated exactly at each sub-step's azimuth, the station motion by cubic
  // Hermite interpolation (StationPoint). One step per point left the periodic solution dependent
  // on the time mesh (engine 0.3.0: 16 -> 24 time elements moved the 4/rev Mz by 1.9 %, with 4
  // sub-steps by 0.1 %; docs/aerodynamics.md). At engine 0.3.7 with the preset's 12 time
  // elements, 4 sub-steps differ from 8 by 0.31 % in the 4/rev My (docs/evaluation.md).
  static constexpr int kMemorySubsteps = 4;

  // A station's motion at a trajectory point and its acceleration s'' (the velocity's rate): the
  // ends of one step of the march. Between them s is the cubic Hermite polynomial of s and s',
  // s' that of s' and s''. Linear interpolation, up to engine 0.3.6, left an h^2 error that
  // kept the paper's 8 time elements 2.8 % off the converged unsteady 4/rev loads.
  struct StationPoint {
    StationMotion motion;
    Eigen::Matrix<double, 6, 1> sdd;
  };

  // The shapes over one step (t from 0 at its start to 1 at its end) of the march's inputs' change
  // for a change of the state at one trajectory point (memoryLinearisation). The interpolated
  // motion moves by h01(t) times the point's own change over the step into the point (the point its
  // end), by h00(t) = 1 - h01(t) over the step out of it, and the displacement also by
  // dpsi h11(t), resp. dpsi h10(t), times the change of the velocity (the Hermite basis). The
  // inputs' sensitivity to the motion, linear in t over a step, adds each shape times (1 - t)
  // (into the point: toward the previous point's sensitivity) or t (out of it).
  enum Shape {
    kRise,          // h01
    kRiseBump,      // h01 (1 - t)
    kFallBump,      // h00 t
    kSlopeIn,       // dpsi h11
    kSlopeOut,      // dpsi h10
    kSlopeInBump,   // dpsi h11 (1 - t)
    kSlopeOutBump,  // dpsi h10 t
    kShapeCount
  };

  // The linear part of one step of the march between trajectory points, per memory variable
  // (aero::MemoryStep::Variable): its decay over the step and, for each Shape, the change at the
  // step's end for an input that changes as shape(t) du over it (its gain).
  struct MarchStep {
    std::array<double, 4> decay{1.0, 1.0, 1.0, 1.0};
    std::array<std::array<double, 4>, kShapeCount> gain{};
  };

  // What the separation point's lag needs of one sub-step of the march at one station: the
  // effective angle alpha_e = alpha_3/4 - X - Y at its end, the decays of X and Y over it, its
  // length in semi-chords and whether it reset the memory.
  struct SeparationSample {
    double alpha_e = 0.0, decay_x = 1.0, decay_y = 1.0, ds = 0.0;
    bool reset = false;
  };

  // Advances every station's memory (state[j] of station j; the separation point is left as it
  // is) from from[j] at psi_from over dpsi > 0 to to[j], in kMemorySubsteps sub-steps, and each
  // station's whole step's linear part into steps[j]; sub-step i of station j into
  // samples[i * stations + j].
  void marchMemory(const StationPoint* from, const StationPoint* to, double psi_from, double dpsi,
                   std::vector<aero::IndicialState>& state, std::vector<MarchStep>& steps,
                   SeparationSample* samples) const;
  // Turns memory_, marched once around the revolution from `start` at the first point (memory_[0]
  // holds the end of the revolution), into the periodic memory of the trajectory. Each linear
  // variable obeys x_k = D_k x_(k-1) + c_k (D_k the decay of the step into point k, c_k
  // independent of x), so its periodic value at the first point is x_0 = (x_end - P x_start) /
  // (1 - P), P the product of the decays around the revolution, and at point k the marched value
  // plus P_k (x_0 - x_start), P_k the product up to k. The separation point then lags its target
  // f(alpha_e) of the periodic X and Y over the sub-steps (samples, [(k S + i) stations + j] for
  // sub-step i of the step into point k, separation_samples_), closed the same way.
  void closeRevolution(const std::vector<aero::IndicialState>& start);
  structure::BladeKinematics kinematics(double psi) const;
  // Every station's motion at the modal state (p, p'): station j's s and sd are rows
  // 6 j .. 6 j + 5 (ModalBlade's stacking).
  struct StationMotions {
    Eigen::VectorXd s, sd;
    StationMotion at(std::size_t j) const {
      const auto row = 6 * static_cast<Eigen::Index>(j);
      return {s.segment<6>(row), sd.segment<6>(row)};
    }
  };
  StationMotions stationMotions(const Eigen::VectorXd& p, const Eigen::VectorXd& pd) const;
  // What the airloads at one azimuth share for any motion: the azimuth, the inflow at the
  // stations and every station's unsteady memory there (empty when there is none).
  struct AzimuthAir {
    Azimuth at;
    StationInflow inflow;
    std::vector<aero::IndicialState> memories;
    const aero::IndicialState* memory(std::size_t j) const {
      return memories.empty() ? nullptr : &memories[j];
    }
  };
  AzimuthAir airAt(double psi) const;
  // Every station's load at its motion at the azimuth of `air`, times its span weight, stacked
  // six rows per station as the maps (their modal airload is station_map^T times it).
  Eigen::VectorXd weightedStationLoads(const StationMotions& motions, const AzimuthAir& air) const;
  // Phi^T F_aero at modal state (p, p') at the azimuth of `air`.
  Eigen::VectorXd modalAirload(const Eigen::VectorXd& p, const Eigen::VectorXd& pd,
                               const AzimuthAir& air) const;
  // The residual without the airloads: Phi^T F_structural(q, q', q'') + the structural damping
  // (forces only).
  Eigen::VectorXd structuralResidual(const response::ModalPoint& point) const;
  // Phi^T f + the structural damping forces at the point, for structural forces f at its state.
  Eigen::VectorXd modalStructuralForce(const structure::StructuralForces& f,
                                       const response::ModalPoint& point) const;
  // Force summation from the station motions and weighted loads at the point (rootLoads).
  loads::LoadVector rootLoads(const response::ModalPoint& point, const StationMotions& motions,
                              const Eigen::VectorXd& weighted_loads) const;
  // The unsteady memory of every station at psi (linear in psi between trajectory points,
  // periodic), or empty when there is none.
  std::vector<aero::IndicialState> memoryAt(double psi) const;

  const structure::BladeModel& blade_;
  std::shared_ptr<const ModalBlade> modal_;
  const BladeAirloads& airloads_;
  const inflow::InflowModel& inflow_;
  OperatingPoint op_;
  double mu_;
  std::function<void()> iteration_hook_;
  std::vector<double> memory_psi_;                        // trajectory azimuths, ascending
  std::vector<std::vector<aero::IndicialState>> memory_;  // [azimuth][station]
  std::vector<std::vector<MarchStep>> memory_steps_;      // the step into each azimuth
  std::vector<SeparationSample> separation_samples_;      // the last march's, reused
};

}  // namespace rotorstudio::aeroelastic
