#pragma once
// A flight-condition sweep as a session stores it (table sweep_points, session_schema.hpp): the
// swept parameter, the model it was evaluated with, and one curve per design, each the design's
// points in the order they were computed (study::runFlightSweep). A point keeps what a vibration
// plot and its CSV need: the swept value, whether it converged (else why not), whether it was
// warm-started, the six 4/rev hub-load amplitudes in model units (forces by m0 Omega^2 R^2,
// moments by m0 Omega^2 R^3) and normalised (forces by the steady thrust, moments by the steady
// torque), and its wall time.
#include <string>
#include <vector>

#include "rotorstudio/loads/load_vector.hpp"
#include "rotorstudio/model/design_vector.hpp"
#include "rotorstudio/study/flight_sweep.hpp"

namespace rotorstudio::database {

struct SweepPointRecord {
  double value = 0.0;  // the swept parameter's value
  bool converged = false;
  bool warm_started = false;
  std::string failure;             // why not converged (empty when converged)
  loads::LoadVector amplitude{};   // 4/rev, model units (zero when not converged)
  loads::LoadVector normalized{};  // 4/rev, F / T and M / Q (zero when not converged)
  double wall_ms = 0.0;
};

struct SweepCurveRecord {
  std::string label;  // the design's name ("baseline", "best of run 2", ...)
  model::DesignVector design;
  std::vector<SweepPointRecord> points;
};

struct SweepRecord {
  long long id = 0;  // the session's (0 before it is stored)
  study::SweepParameter parameter = study::SweepParameter::AdvanceRatio;
  std::string model;       // what was evaluated, e.g. "Linear (Drees) inflow, ..." (as given)
  std::string created_at;  // UTC, ISO 8601, set when stored
  std::vector<SweepCurveRecord> curves;
};

// The stored form of an engine sweep point (the amplitudes of a converged point only).
SweepPointRecord sweepPointRecord(const study::SweepPoint& point);

}  // namespace rotorstudio::database
