#pragma once
// What a run reports to the GUI thread: immutable values copied into queued signals (never
// pointers into the worker). RunSnapshot is one generation, RunSummary the end of a run.
#include <QMetaType>
#include <QString>

#include <array>
#include <cstddef>
#include <memory>
#include <vector>

#include "rotorstudio/aeroelastic/rotor_evaluation.hpp"
#include "rotorstudio/database/session.hpp"
#include "rotorstudio/study/study_runner.hpp"
#include "rotorstudio/study/study_spec.hpp"
#include "rotorstudio/ui/candidate_timing.hpp"

namespace rotorstudio::ui {

// A design's responses over one revolution, as the azimuth plots show them: blade tip flap and
// lag (w/R, v/R), tip torsion (deg) and the fixed-frame hub loads Fz, Mx, My (model units).
// Every vector has one entry per azimuth station of psi_deg.
struct AzimuthResponse {
  std::vector<double> psi_deg, flap, lag, torsion_deg, Fz, Mx, My;
  bool empty() const { return psi_deg.empty(); }
};

// From a full evaluation (computed in the worker) or a stored response (a session's table).
AzimuthResponse azimuthResponse(const aeroelastic::Evaluation& evaluation);
AzimuthResponse azimuthResponse(const database::ResponseRecord& record);

// One complete generation of a run, self-contained: the plots can be drawn from the latest
// snapshot alone plus the convergence history the receiver accumulates.
struct RunSnapshot {
  int generation = 0;                                 // 0: the initial population
  int generations = 0;                                // requested (after the initial population)
  double best_objective = 0.0, mean_objective = 0.0;  // +infinity when nothing converged
  int failed = 0;
  std::array<double, 4> best_design{};        // EIy, EIz, GJ, mass
  std::array<double, 4> baseline_design{};    // the rotor's baseline X_b, same order
  std::array<double, 6> reduction_percent{};  // 4/rev loads of the best against the baseline
  std::size_t evaluations = 0;                // designs sent so far (cache hits included)
  std::size_t total_evaluations = 0;          // designs a run to the last generation sends
  std::size_t computed = 0;                   // evaluations actually computed
  double wall_s = 0.0;                        // since the run started
  CandidateTiming timing;                     // of the candidates evaluated so far
  int parallel = 1;                           // candidates evaluated at once (threads, population)
  AzimuthResponse baseline, best;             // responses of the baseline and of the best so far
  std::vector<study::FrontPoint> front;       // a pareto run's front (study::StudyProgress)
};

// How a run ended. `status` is the GA's ("completed", "stalled", "stopped") or "failed", with
// `message` saying why; `run_id` is the session's run (0 for a run not kept in a session), and
// `memory_run` the whole record of a run kept in memory (null for a session's run).
class MemoryRun;
struct RunSummary {
  QString status;
  QString message;
  long long run_id = 0;
  int generations = -1;  // the last complete generation (-1: none)
  double best_objective = 0.0;
  double wall_s = 0.0;
  std::array<double, 4> best_design{};  // the best design found (the baseline if none)
  study::StudySpec study;               // the study the run ran
  std::shared_ptr<const MemoryRun> memory_run;
};

}  // namespace rotorstudio::ui

Q_DECLARE_METATYPE(rotorstudio::ui::RunSnapshot)
Q_DECLARE_METATYPE(rotorstudio::ui::RunSummary)
