#pragma once
// One evaluation of the rotor as given (rotor_evaluation.cpp): evaluateRotor's contract without
// the continuations that follow some of its failures (continuation.cpp; docs/model.md section 7,
// "Continuations").
#include "rotorstudio/aeroelastic/rotor_evaluation.hpp"

namespace rotorstudio::aeroelastic::detail {

struct DirectEvaluation {
  Evaluation evaluation;
  // Not converged because a trim ran out of EvaluationOptions::max_trim_iterations (not a
  // response solve's failure, nor a spent budget).
  bool trim_exhausted = false;
  // Not converged because its last periodic response solve failed (did not converge, or ran
  // into a non-finite state), and not for the budget.
  bool response_failed = false;
};

DirectEvaluation evaluateDirect(const model::RotorSpec& rotor, const EvaluationOptions& options);

}  // namespace rotorstudio::aeroelastic::detail
