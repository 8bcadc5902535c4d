#include "rotorstudio/study/design_sensitivity.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "rotorstudio/aeroelastic/warm_started_evaluation.hpp"
#include "rotorstudio/optim/objectives.hpp"

namespace rotorstudio::study {

namespace {

// The normalised loads and the two objectives of one evaluation.
struct Outputs {
  loads::LoadVector loads{};
  double euclidean = 0.0, minmax = 0.0;
};

Outputs outputsOf(const aeroelastic::Evaluation& e, const loads::LoadVector& baseline) {
  return {e.vibratory.normalized, optim::euclideanObjective(e.vibratory.normalized),
          optim::minMaxObjective(e.vibratory.normalized, baseline)};
}

}  // namespace

double defaultRelativeStep() {
  return std::cbrt(aeroelastic::EvaluationOptions{}.trim_tolerance);
}

DesignSensitivities designSensitivities(const model::RotorSpec& rotor, const model::DesignVector& x,
                                        const loads::LoadVector& baseline_normalized,
                                        double relative_step,
                                        const aeroelastic::Evaluation* evaluated) {
  if (!(relative_step > 0.0 && relative_step < 0.5))
    throw std::invalid_argument("the relative step must lie in (0, 0.5)");
  const aeroelastic::Evaluation centre =
      evaluated ? *evaluated
                : aeroelastic::evaluateRotor(model::applyDesign(rotor, x, "design"), {});
  if (!centre.converged)
    throw std::runtime_error("the design does not converge: " + centre.failure);
  DesignSensitivities out;
  out.design = toDesignResult(x, centre);
  out.relative_step = relative_step;
  // The design with variable i moved by `delta`, warm-started from the design's solution.
  const auto moved = [&](std::size_t i, double delta) {
    auto a = x.asArray();
    a[i] += delta;
    const aeroelastic::WarmStartedEvaluation e = aeroelastic::evaluateWarmStarted(
        model::applyDesign(rotor, model::DesignVector::fromArray(a), "design"), {},
        centre.warm_start);
    if (!e.evaluation.converged)
      throw std::runtime_error(std::string("the design with ") + model::kDesignVariableNames[i] +
                               " moved by " + std::to_string(delta) +
                               " does not converge: " + e.evaluation.failure);
    return outputsOf(e.evaluation, baseline_normalized);
  };
  for (std::size_t i = 0; i < 4; ++i) {
    VariableSensitivity& v = out.variables[i];
    v.value = x.asArray()[i];
    v.step = relative_step * std::abs(v.value);
    const Outputs up = moved(i, v.step), down = moved(i, -v.step);
    const Outputs half_up = moved(i, 0.5 * v.step), half_down = moved(i, -0.5 * v.step);
    const auto central = [](double plus, double minus, double h) {
      return (plus - minus) / (2 * h);
    };
    for (std::size_t k = 0; k < 6; ++k) {
      v.loads[k] = {central(up.loads[k], down.loads[k], v.step),
                    central(half_up.loads[k], half_down.loads[k], 0.5 * v.step)};
    }
    v.euclidean = {central(up.euclidean, down.euclidean, v.step),
                   central(half_up.euclidean, half_down.euclidean, 0.5 * v.step)};
    v.minmax = {central(up.minmax, down.minmax, v.step),
                central(half_up.minmax, half_down.minmax, 0.5 * v.step)};
  }
  return out;
}

}  // namespace rotorstudio::study
