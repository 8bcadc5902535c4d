// evaluateRotor: the direct evaluation (rotor_evaluation.cpp), and when its trim ran out of
// iterations, a continuation in the blade's stiffness (docs/model.md section 7, "Solution"): the
// rotor with EIy, EIz and GJ times kTuning.continuation_stiffness in turn, each stage warm-
// starting the next and the last warm-starting the rotor as given. A stiff blade's trim can fold
// back (the trimmed thrust has a maximum) below a trim on a more deeply stalled branch that a
// softer blade reaches directly. The budget is the whole evaluation's.
#include <algorithm>
#include <array>
#include <chrono>
#include <string>

#include "direct_evaluation.hpp"
#include "evaluation_tuning.hpp"

namespace rotorstudio::aeroelastic {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

model::RotorSpec withStiffnessTimes(const model::RotorSpec& rotor, double factor) {
  model::RotorSpec out = rotor;
  for (auto& s : out.sections) {
    s.EIy *= factor;
    s.EIz *= factor;
    s.GJ *= factor;
  }
  return out;
}

std::string factorText(double factor) {
  const std::string text = std::to_string(factor);
  return text.substr(0, text.find_last_not_of('0') + 1);
}

// The evaluation's cap that a stage's spent (the stage's own cap is what was left of it).
std::string spent(const EvaluationBudget& budget, int iterations) {
  if (budget.response_iterations > 0 && iterations >= budget.response_iterations)
    return "the evaluation's budget of " + std::to_string(budget.response_iterations) +
           " response iterations";
  return "the evaluation's wall-clock cap of " + factorText(budget.wall_s) + " s";
}

// The continuation after the direct evaluation `direct` ran out of trim iterations: the
// rotor as given, trimmed from the last stage, or `direct` with the failed stage's reason added
// to its failure.
Evaluation continueInStiffness(const model::RotorSpec& rotor, const EvaluationOptions& options,
                               const Evaluation& direct, Clock::time_point start) {
  const EvaluationBudget& budget = options.budget;
  int iterations = direct.response_iterations, trim_iterations = direct.trim_iterations,
      solves = direct.response_solves;
  EvaluationOptions stage = options;
  stage.warm_start = nullptr;
  std::array<double, kTuning.continuation_stiffness.size() + 1> factors{};
  std::copy(kTuning.continuation_stiffness.begin(), kTuning.continuation_stiffness.end(),
            factors.begin());
  factors.back() = 1.0;
  for (const double factor : factors) {
    if (budget.response_iterations > 0) {
      stage.budget.response_iterations = budget.response_iterations - iterations;
      if (stage.budget.response_iterations <= 0)
        return direct;
    }
    if (budget.wall_s > 0.0) {
      stage.budget.wall_s = budget.wall_s - secondsSince(start);
      if (stage.budget.wall_s <= 0.0)
        return direct;
    }
    detail::DirectEvaluation e =
        detail::evaluateDirect(factor < 1.0 ? withStiffnessTimes(rotor, factor) : rotor, stage);
    iterations += e.evaluation.response_iterations;
    trim_iterations += e.evaluation.trim_iterations;
    solves += e.evaluation.response_solves;
    if (!e.evaluation.converged) {
      Evaluation out = direct;
      out.response_iterations = iterations;
      out.over_budget = e.evaluation.over_budget;
      if (out.over_budget) {
        out.failure = spent(budget, iterations) +
                      " is spent, in the continuation in stiffness after: " + direct.failure;
      } else {
        out.failure += "; continued from the blade with " +
                       factorText(kTuning.continuation_stiffness[0]) +
                       " of its stiffness, the stage at " + factorText(factor) +
                       " failed: " + e.evaluation.failure;
      }
      return out;
    }
    stage.warm_start = e.evaluation.warm_start;
    if (factor == 1.0) {
      e.evaluation.response_iterations = iterations;
      e.evaluation.trim_iterations = trim_iterations;
      e.evaluation.response_solves = solves;
      return std::move(e.evaluation);
    }
  }
  return direct;  // not reached: the last factor is 1
}

}  // namespace

Evaluation evaluateRotor(const model::RotorSpec& rotor, const EvaluationOptions& options) {
  const auto start = Clock::now();
  detail::DirectEvaluation direct = detail::evaluateDirect(rotor, options);
  if (!direct.trim_exhausted)
    return std::move(direct.evaluation);
  Evaluation out = continueInStiffness(rotor, options, direct.evaluation, start);
  out.wall_ms = 1e3 * secondsSince(start);
  return out;
}

}  // namespace rotorstudio::aeroelastic
