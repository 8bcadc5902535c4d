#include "rotorstudio/aeroelastic/warm_started_evaluation.hpp"

#include <exception>
#include <utility>

#include "rotorstudio/aeroelastic/evaluation_budget.hpp"

namespace rotorstudio::aeroelastic {

WarmStartedEvaluation evaluateWarmStarted(const model::RotorSpec& rotor, EvaluationOptions options,
                                          std::shared_ptr<const EvaluationWarmStart> warm) {
  if (warm) {
    options.warm_start = std::move(warm);
    try {
      Evaluation e = evaluateRotor(rotor, options);
      if (e.converged || e.over_budget)
        return {std::move(e), true};
    } catch (const EvaluationCancelled&) {
      throw;
    } catch (const std::exception&) {  // retried from rest, which throws what it finds itself
    }
  }
  options.warm_start = nullptr;
  return {evaluateRotor(rotor, options), false};
}

}  // namespace rotorstudio::aeroelastic
