// evaluateRotor: the direct evaluation (rotor_evaluation.cpp), and when it fails in a way a
// continuation can cross, the rotor reached through a sequence of nearby rotors, each stage
// warm-starting the next and the last warm-starting the rotor as given (docs/model.md section 7,
// "Continuations"). The budget is the whole evaluation's.
// - A trim that ran out of its iterations: a continuation in the blade's stiffness, EIy, EIz and
//   GJ times kTuning.continuation_stiffness in turn. A stiff blade's trim can fold back (the
//   trimmed thrust has a maximum) below a trim on a more deeply stalled branch that a softer
//   blade reaches directly.
// - A periodic response that did not converge: a continuation in modal structural damping, from
//   kTuning.continuation_damping down to the rotor's own. A mode with almost no damping (the
//   Floquet analysis shows one: response/floquet_stability.hpp) leaves Newton on the periodic
//   response without a basin wide enough for the trim's steps; with damping it converges, and the
//   damped solutions lead continuously to the undamped one.
#include <algorithm>
#include <chrono>
#include <functional>
#include <string>
#include <vector>

#include "direct_evaluation.hpp"
#include "evaluation_tuning.hpp"

namespace rotorstudio::aeroelastic {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::string numberText(double value) {
  const std::string text = std::to_string(value);
  return text.substr(0, text.find_last_not_of('0') + 1);
}

// The evaluation's cap that a stage's spent (the stage's own cap is what was left of it).
std::string spent(const EvaluationBudget& budget, int iterations) {
  if (budget.response_iterations > 0 && iterations >= budget.response_iterations)
    return "the evaluation's budget of " + std::to_string(budget.response_iterations) +
           " response iterations";
  return "the evaluation's wall-clock cap of " + numberText(budget.wall_s) + " s";
}

// A one-parameter path to the rotor as given: the rotor at each stage's value (the last stage
// is the rotor itself), and how its first stage and a stage are named in a failure.
struct Continuation {
  std::string name;            // "stiffness", as in "the continuation in stiffness"
  std::vector<double> stages;  // the stages' values before the rotor as given
  std::function<model::RotorSpec(double)> rotorAt;
  std::function<std::string(double)> stageText;  // "the blade with 0.1 of its stiffness"
};

Continuation inStiffness(const model::RotorSpec& rotor) {
  return {
      "stiffness",
      {kTuning.continuation_stiffness.begin(), kTuning.continuation_stiffness.end()},
      [rotor](double factor) {
        model::RotorSpec out = rotor;
        for (auto& s : out.sections) {
          s.EIy *= factor;
          s.EIz *= factor;
          s.GJ *= factor;
        }
        return out;
      },
      [](double factor) { return "the blade with " + numberText(factor) + " of its stiffness"; }};
}

Continuation inDamping(const model::RotorSpec& rotor) {
  std::vector<double> stages;
  for (const double d : kTuning.continuation_damping) {
    if (d > rotor.analysis.structural_damping)
      stages.push_back(d);
  }
  return {
      "structural damping", stages,
      [rotor](double damping) {
        model::RotorSpec out = rotor;
        out.analysis.structural_damping = damping;
        return out;
      },
      [](double damping) { return numberText(100.0 * damping) + " % modal structural damping"; }};
}

// The continuation after the direct evaluation `direct` failed: the rotor as given, reached
// from the last stage, or `direct` with the failed stage's reason added to its failure.
Evaluation continueFrom(const model::RotorSpec& rotor, const EvaluationOptions& options,
                        const Evaluation& direct, Clock::time_point start,
                        const Continuation& path) {
  if (path.stages.empty())
    return direct;
  const EvaluationBudget& budget = options.budget;
  int iterations = direct.response_iterations, trim_iterations = direct.trim_iterations,
      solves = direct.response_solves;
  EvaluationOptions stage = options;
  stage.warm_start = nullptr;
  for (std::size_t i = 0; i <= path.stages.size(); ++i) {
    const bool last = i == path.stages.size();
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
    stage.stability = last && options.stability;  // only the rotor as given is analysed
    detail::DirectEvaluation e =
        detail::evaluateDirect(last ? rotor : path.rotorAt(path.stages[i]), stage);
    iterations += e.evaluation.response_iterations;
    trim_iterations += e.evaluation.trim_iterations;
    solves += e.evaluation.response_solves;
    if (!e.evaluation.converged) {
      Evaluation out = direct;
      out.response_iterations = iterations;
      out.over_budget = e.evaluation.over_budget;
      if (out.over_budget) {
        out.failure = spent(budget, iterations) + " is spent, in the continuation in " + path.name +
                      " after: " + direct.failure;
      } else {
        out.failure += "; continued from " + path.stageText(path.stages.front()) + ", " +
                       (last ? std::string("the rotor as given") : path.stageText(path.stages[i])) +
                       " failed: " + e.evaluation.failure;
      }
      return out;
    }
    stage.warm_start = e.evaluation.warm_start;
    if (last) {
      e.evaluation.response_iterations = iterations;
      e.evaluation.trim_iterations = trim_iterations;
      e.evaluation.response_solves = solves;
      return std::move(e.evaluation);
    }
  }
  return direct;  // not reached: the last stage returns
}

}  // namespace

Evaluation evaluateRotor(const model::RotorSpec& rotor, const EvaluationOptions& options) {
  const auto start = Clock::now();
  detail::DirectEvaluation direct = detail::evaluateDirect(rotor, options);
  Evaluation out;
  if (direct.trim_exhausted)
    out = continueFrom(rotor, options, direct.evaluation, start, inStiffness(rotor));
  else if (direct.response_failed)
    out = continueFrom(rotor, options, direct.evaluation, start, inDamping(rotor));
  else
    return std::move(direct.evaluation);
  out.wall_ms = 1e3 * secondsSince(start);
  return out;
}

}  // namespace rotorstudio::aeroelastic
