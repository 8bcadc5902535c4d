#pragma once
// The coupling of an evaluation's inflow model with the blade (docs/model.md section 6): what the
// trim loop of rotor_evaluation.cpp asks of an inflow model beyond the inflow itself, so that the
// loop never needs to know which model it flies. A momentum model (uniform, linear Drees) follows
// the thrust the trim state requires and needs no coupling. The free wake is solved for the
// blade's bound circulation, the trim redone with the wake's inflow frozen, and so on until the
// inflow settles (FreeWakeCoupling, inflow_coupling.cpp).
#include <functional>
#include <memory>
#include <string>

#include "rotorstudio/aeroelastic/blade_airloads.hpp"
#include "rotorstudio/aeroelastic/rotor_evaluation.hpp"
#include "rotorstudio/inflow/inflow_model.hpp"
#include "rotorstudio/inflow/inflow_state.hpp"
#include "rotorstudio/model/rotor_spec.hpp"

namespace rotorstudio::numerics {
class ThreadPool;
}

namespace rotorstudio::aeroelastic {

// The inflow state at one trim state (the thrust it requires, mu, shaft tilt), with `circulation`
// (may be null) as the blade's bound circulation.
using StateAt = std::function<inflow::InflowState(const inflow::CirculationGrid* circulation)>;

// What a coupling needs of the evaluation it couples (rotor_evaluation.cpp's Evaluator).
class CouplingHost {
 public:
  // The inflow state at the current trim.
  virtual StateAt stateAtTrim() const = 0;
  // The reference blade's bound circulation and lifting-line height from the current response,
  // on `steps` equal azimuth steps.
  virtual inflow::CirculationGrid circulation(int steps) = 0;
  // Re-solves the response with the inflow as it now is and trims to the coupling's tolerance;
  // false when either fails (the host keeps the reason, out.converged is false).
  virtual bool retrim(Evaluation& out) = 0;
  // The trim state, response and trim Jacobian are kept, and later put back.
  virtual void saveTrim() = 0;
  virtual void restoreTrim() = 0;

 protected:
  ~CouplingHost() = default;
};

class InflowCoupling {
 public:
  virtual ~InflowCoupling() = default;

  virtual const inflow::InflowModel& inflow() const = 0;
  // The inflow for a response solve at trim state `state`.
  virtual void update(const StateAt& state) = 0;
  // Whether the inflow depends on the blade's circulation: the trims before couple() then need
  // only the coupling's tolerance, and couple() must run after the first trim.
  virtual bool coupled() const { return false; }
  // A warm start's inflow state as this evaluation's starting point, where it applies.
  virtual void resume(const EvaluationWarmStart& /*warm*/, const StateAt& /*state*/) {}
  // Couples inflow and trim to convergence from a trimmed host; sets out.converged and, when it
  // fails, `failure`. `plain_couplings`: EvaluationOptions::plain_wake_couplings.
  virtual void couple(CouplingHost& /*host*/, Evaluation& /*out*/, std::string& /*failure*/,
                      int /*plain_couplings*/) {}
  // The inflow's summary (out.inflow's model numbers, out.wake) at the converged trim state.
  virtual void summarize(Evaluation& out, const StateAt& state,
                         const BladeAirloads& airloads) const = 0;
  // What a converged evaluation leaves of its inflow for the next one.
  virtual void keep(EvaluationWarmStart& /*next*/) const {}
};

// The coupling of the rotor's inflow model (analysis.inflow); `pool` (may be null) for the free
// wake's Biot-Savart sums.
std::unique_ptr<InflowCoupling> makeInflowCoupling(const model::RotorSpec& rotor,
                                                   numerics::ThreadPool* pool);

}  // namespace rotorstudio::aeroelastic
