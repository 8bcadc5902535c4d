#pragma once
// An evaluation warm-started from a neighbour's solution (a study's baseline, the previous point
// of a sweep), retried from rest when the warm start does not lead to convergence: a warm start
// is a guess, and a design or flight condition far from it can converge from rest where the
// guess leads astray (docs/model.md section 7, "Solution").
#include <memory>

#include "rotorstudio/aeroelastic/rotor_evaluation.hpp"

namespace rotorstudio::aeroelastic {

struct WarmStartedEvaluation {
  Evaluation evaluation;
  bool warm_started = false;  // the evaluation returned is the warm-started one
};

// `rotor` evaluated with `options`, warm-started from `warm` when it is given. A warm-started
// evaluation that does not converge, unless it spent its budget (the budget is the candidate's:
// not spent again from rest), or that throws is retried from rest; the retry's exceptions go to
// the caller. EvaluationCancelled is passed on at once.
WarmStartedEvaluation evaluateWarmStarted(const model::RotorSpec& rotor, EvaluationOptions options,
                                          std::shared_ptr<const EvaluationWarmStart> warm);

}  // namespace rotorstudio::aeroelastic
