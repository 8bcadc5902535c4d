#include "inflow_coupling.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "evaluation_tuning.hpp"
#include "rotorstudio/inflow/drees_inflow.hpp"
#include "rotorstudio/inflow/free_wake_inflow.hpp"
#include "rotorstudio/inflow/uniform_inflow.hpp"
#include "rotorstudio/input_error.hpp"

namespace rotorstudio::aeroelastic {

namespace {

// A momentum model: its inflow follows the thrust the trim state requires, so the trim residual
// is a fixed function of the trim state and the inflow is consistent with the rotor thrust at
// convergence. Nothing to couple.
template <typename Model>
class MomentumCoupling final : public InflowCoupling {
 public:
  const inflow::InflowModel& inflow() const override { return model_; }
  void update(const StateAt& state) override { model_.update(state(nullptr)); }
  void summarize(Evaluation& out, const StateAt& /*state*/,
                 const BladeAirloads& /*airloads*/) const override {
    if constexpr (std::is_same_v<Model, inflow::DreesInflow>) {
      out.inflow.lambda0 = model_.lambda0();
      out.inflow.kx = model_.coefficients().kx;
      out.inflow.ky = model_.coefficients().ky;
    } else {
      out.inflow.lambda0 = model_.solution().induced_lambda;
    }
  }

 private:
  Model model_;
};

// The free wake of the rotor (free_wake.hpp): the rotor file's analysis.free_wake settings, the
// blade's chord and root cut-out, air's viscosity at the rotor's speed and radius.
inflow::FreeWakeConfig wakeConfig(const model::RotorSpec& rotor) {
  inflow::FreeWakeConfig c;
  c.settings = rotor.analysis.free_wake;
  c.chord = rotor.chord_over_radius;
  c.root_cutout = rotor.root_cutout;
  // Every blade's trailed near wake, the reference blade's own included, on the near-wake
  // lattice from the root cut-out to the tip (docs/free_wake.md: the indicial aerodynamics
  // carries the near shed wake only, so the trailed part must be the wake's), solved implicitly
  // with the blade elements through the circulation's sensitivity (the host's circulation()).
  // The tip loss is then the wake's: the airloads apply no Prandtl factor
  // (FreeWakeInflow::resolvesTipVortex).
  // Near-wake trailers where the slowest tangential speed rho - mu reaches 0.1 (at mu = 0.3 from
  // 0.4 R out; in hover the whole span): inboard, where the sections slow to u_t < 0.1 or
  // reverse, the attached-flow sensitivity is not their response and the near wake's Newton step
  // cycles (CHANGELOG.md, 0.4.2, has the candidates that did).
  c.near_wake = inflow::NearWake::Trailers;
  c.near_wake_min_speed = 0.1;
  c.far_wake_cylinder = rotor.analysis.free_wake.far_wake == model::FarWake::Cylinder;
  c.viscosity =
      inflow::modelViscosity(inflow::kAirKinematicViscosity, rotor.omega_rad_s, rotor.radius_m);
  return c;
}

// grid <- previous + factor (grid - previous), for the circulation and the lifting line's
// height (the same grid shape: the wake's azimuth grid and the airload stations).
void relax(inflow::CirculationGrid& grid, const inflow::CirculationGrid& previous, double factor) {
  if (previous.gamma.rows() != grid.gamma.rows() || previous.gamma.cols() != grid.gamma.cols())
    throw std::logic_error("free wake coupling: the circulation grid changed shape");
  grid.gamma = previous.gamma + factor * (grid.gamma - previous.gamma);
  if (previous.height.size() == grid.height.size())
    grid.height = previous.height + factor * (grid.height - previous.height);
}

// The trim-wake coupling with the free wake (docs/model.md section 6). Before its first coupling
// the wake's inflow is the momentum inflow of the trim state's thrust; once solved, the wake's
// induced inflow stays frozen during a trim (geometry and circulation of the last coupling) and
// only the through-flow mu tan(alpha_s) follows the trim state.
class FreeWakeCoupling final : public InflowCoupling {
 public:
  FreeWakeCoupling(const model::RotorSpec& rotor, numerics::ThreadPool* pool)
      : rotor_(rotor),
        pool_(pool),
        wake_(std::make_unique<inflow::FreeWakeInflow>(wakeConfig(rotor), pool)) {}

  const inflow::InflowModel& inflow() const override { return *wake_; }
  bool coupled() const override { return true; }

  void update(const StateAt& state) override {
    if (circulation_)
      wake_->updateFrozenGeometry(state(&*circulation_));
    else
      wake_->update(state(nullptr));
  }

  // The warm start's wake and circulation become this evaluation's first coupling
  // (FreeWakeInflow::resume). A warm start without them, or of another wake grid or station
  // layout, leaves the wake to start cold.
  void resume(const EvaluationWarmStart& warm, const StateAt& state) override {
    if (!warm.wake || !warm.circulation)
      return;
    try {
      wake_->resume(warm.wake, state(&*warm.circulation));
    } catch (const InputError&) {
      return;  // not this wake's grid: the wake starts cold
    }
    circulation_ = warm.circulation;
    resumed_ = true;
  }

  // Plain fixed-point couplings first; if they end in a cycle instead of converging (a close
  // vortex passage that jumps between two states, docs/free_wake.md), once more from the same
  // trim with a new wake and the circulation under-relaxed.
  void couple(CouplingHost& host, Evaluation& out, std::string& failure,
              int plain_couplings) override {
    plain_couplings_ = plain_couplings;
    host.saveTrim();
    if (attempt(host, out, failure, 1.0, plain_couplings) != End::Cycled)
      return;
    host.restoreTrim();
    wake_ = std::make_unique<inflow::FreeWakeInflow>(wakeConfig(rotor_), pool_);
    circulation_.reset();
    resumed_ = false;
    update(host.stateAtTrim());
    attempt(host, out, failure, kTuning.coupling_relaxation, kTuning.max_relaxed_couplings);
  }

  void summarize(Evaluation& out, const StateAt& state,
                 const BladeAirloads& airloads) const override {
    if (!wake_->usesWake())
      return;
    out.wake.used = true;
    out.wake.iterations = wake_->wake().iterations;
    out.wake.rms_change = wake_->wake().rms_change;
    out.wake.geometry = wake_->wake().geometry;
    if (circulation_)
      out.wake.disk_mean_lambda_i = wake_->meanInflowBetweenBlades(state(&*circulation_));
    fitLinearInflow(out.inflow, airloads);
  }

  void keep(EvaluationWarmStart& next) const override {
    if (circulation_) {
      next.wake = wake_->sharedWake();
      next.circulation = circulation_;
    }
  }

 private:
  enum class End { Converged, Failed, Cycled };

  // The wake is solved for the bound circulation of the trimmed response, the trim is redone
  // with that inflow frozen, and so on until the induced inflow changes by less than
  // kTuning.wake_inflow_tolerance of its peak between couplings (from the third on: the first
  // two wakes are solved loosely, EvaluationTuning::wakeLooseness). From the third coupling on,
  // the wake is solved for the circulation relaxed by `relaxation`, G + relaxation (G_trimmed -
  // G), G the one of the previous coupling (the same for the lifting line's height); the change
  // between couplings is then measured as the unrelaxed step's, the measured change over
  // `relaxation`. Cycled: no convergence in `couplings`. A resumed wake enters as the first
  // coupling's: the first coupling here counts as the second (solved to the second coupling's
  // looseness, its change from the resumed inflow measured), and the coupling converges, as
  // ever, only on a wake solved to the full tolerance.
  End attempt(CouplingHost& host, Evaluation& out, std::string& failure, double relaxation,
              int couplings) {
    std::optional<Eigen::MatrixXd> previous;
    const int first = resumed_ ? 2 : 1;
    if (resumed_)
      previous = wake_->wake().induced_lambda;
    for (int coupling = first; coupling < first + couplings; ++coupling) {
      inflow::CirculationGrid circulation = host.circulation(azimuthSteps());
      const double step = coupling >= 3 && circulation_ ? relaxation : 1.0;
      if (step < 1.0)
        relax(circulation, *circulation_, step);
      try {
        wake_->update(host.stateAtTrim()(&circulation),
                      kTuning.wakeLooseness(coupling) * rotor_.analysis.free_wake.tolerance);
        circulation_ = std::move(circulation);
      } catch (const inflow::InflowNotConverged& e) {
        out.converged = false;
        failure = std::string("free wake: ") + e.what();
        return End::Failed;
      }
      ++out.wake.couplings;
      const Eigen::MatrixXd& induced = wake_->wake().induced_lambda;
      if (previous) {
        const double peak = std::max(induced.cwiseAbs().maxCoeff(), 1e-12);
        out.wake.inflow_change = (induced - *previous).cwiseAbs().maxCoeff() / peak / step;
      }
      previous = induced;
      // Re-trim with the new inflow (warm: the response and the Jacobian carry over).
      if (!host.retrim(out))
        return End::Failed;
      if (kTuning.wakeLooseness(coupling) == 1.0 &&
          out.wake.inflow_change < kTuning.wake_inflow_tolerance)
        return End::Converged;
    }
    out.converged = false;
    failure = "the free wake and the trim did not converge together in " +
              std::to_string(plain_couplings_) + " plain and " +
              std::to_string(kTuning.max_relaxed_couplings) + " relaxed couplings (inflow change " +
              std::to_string(out.wake.inflow_change) + ")";
    return End::Cycled;
  }

  // The wake's azimuth steps: its geometry's once solved, else those of the rotor file's d psi.
  int azimuthSteps() const {
    return wake_->wake().geometry.empty()
               ? static_cast<int>(
                     std::lround(2.0 * std::numbers::pi / rotor_.analysis.free_wake.dpsi))
               : wake_->wake().geometry.azimuths;
  }

  // The Drees form lambda_i = lambda_0 (1 + kx x cos psi + ky x sin psi) fitted by least
  // squares to the free wake's induced inflow at the aerodynamic stations (area weights x dx),
  // so that the free wake's inflow compares with the linear model in the same three numbers.
  void fitLinearInflow(InflowSummary& s, const BladeAirloads& airloads) const {
    Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
    Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
    const int steps = 72;
    for (std::size_t j = 0; j < airloads.stations().size(); ++j) {
      const double x = airloads.stations()[j], w = x * airloads.weights()[j];
      for (int k = 0; k < steps; ++k) {
        const double psi = 2.0 * std::numbers::pi * k / steps;
        const Eigen::Vector3d basis(1.0, x * std::cos(psi), x * std::sin(psi));
        normal += w * basis * basis.transpose();
        rhs += w * basis * wake_->inducedLambda(x, psi);
      }
    }
    const Eigen::Vector3d c = normal.ldlt().solve(rhs);  // lambda_0, lambda_0 kx, lambda_0 ky
    s.lambda0 = c(0);
    s.kx = c(0) != 0.0 ? c(1) / c(0) : 0.0;
    s.ky = c(0) != 0.0 ? c(2) / c(0) : 0.0;
  }

  const model::RotorSpec& rotor_;
  numerics::ThreadPool* pool_;
  std::unique_ptr<inflow::FreeWakeInflow> wake_;
  std::optional<inflow::CirculationGrid> circulation_;  // of the last coupling
  bool resumed_ = false;  // the wake was resumed from a warm start (resume)
  int plain_couplings_ = 0;
};

}  // namespace

std::unique_ptr<InflowCoupling> makeInflowCoupling(const model::RotorSpec& rotor,
                                                   numerics::ThreadPool* pool) {
  switch (rotor.analysis.inflow) {
    case model::InflowKind::Uniform:
      return std::make_unique<MomentumCoupling<inflow::UniformInflow>>();
    case model::InflowKind::Linear:
      return std::make_unique<MomentumCoupling<inflow::DreesInflow>>();
    case model::InflowKind::FreeWake:
      return std::make_unique<FreeWakeCoupling>(rotor, pool);
  }
  throw InputError("rotor", "analysis.inflow", "unknown inflow model");
}

}  // namespace rotorstudio::aeroelastic
