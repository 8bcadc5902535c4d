#pragma once
// One evaluation of the rotor as given (rotor_evaluation.cpp): evaluateRotor's contract without
// the continuation in blade stiffness that follows a trim run out of its iterations
// (stiffness_continuation.cpp; docs/model.md section 7, "Solution").
#include "rotorstudio/aeroelastic/rotor_evaluation.hpp"

namespace rotorstudio::aeroelastic::detail {

struct DirectEvaluation {
  Evaluation evaluation;
  // Not converged because a trim ran out of EvaluationOptions::max_trim_iterations (not a
  // response solve's failure, nor a spent budget).
  bool trim_exhausted = false;
};

DirectEvaluation evaluateDirect(const model::RotorSpec& rotor, const EvaluationOptions& options);

}  // namespace rotorstudio::aeroelastic::detail
