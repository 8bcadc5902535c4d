#include "rotorstudio/study/design_result.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "rotorstudio/optim/objectives.hpp"
#include "rotorstudio/study/pareto_objectives.hpp"

namespace rotorstudio::study {

std::array<double, kTrimValues> trimValues(const aeroelastic::TrimSummary& t) {
  std::array<double, kTrimValues> v = {t.controls.theta0,
                                       t.controls.theta1c,
                                       t.controls.theta1s,
                                       t.controls.shaft_tilt,
                                       t.controls.shaft_roll,
                                       t.tail_thrust,
                                       t.ct,
                                       t.beta0,
                                       t.beta1c,
                                       t.beta1s};
  std::copy(t.residual.begin(), t.residual.end(), v.begin() + 10);
  return v;
}

aeroelastic::TrimSummary trimFromValues(const std::array<double, kTrimValues>& v) {
  aeroelastic::TrimSummary t;
  t.controls = {v[0], v[1], v[2], v[3], v[4]};
  t.tail_thrust = v[5];
  t.ct = v[6];
  t.beta0 = v[7];
  t.beta1c = v[8];
  t.beta1s = v[9];
  std::copy(v.begin() + 10, v.end(), t.residual.begin());
  return t;
}

DesignResult toDesignResult(const model::DesignVector& x, const aeroelastic::Evaluation& e) {
  DesignResult r;
  r.design = x;
  r.converged = e.converged;
  r.failure = e.failure;
  r.normalized = e.vibratory.normalized;
  r.steady = e.vibratory.steady;
  r.trim = e.trim;
  r.trim_iterations = e.trim_iterations;
  r.response_solves = e.response_solves;
  r.wall_ms = e.wall_ms;
  if (r.converged) {
    for (const double f : r.normalized) {
      if (!std::isfinite(f) || f <= 0.0) {
        r.converged = false;
        r.failure = "the 4/rev hub loads are not finite and positive";
      }
    }
  }
  return r;
}

double objectiveOf(const DesignResult& r, const ObjectiveSpec& objective,
                   const loads::LoadVector& baseline) {
  if (!r.converged)
    return kFailedObjective;
  switch (objective.kind) {
    case ObjectiveKind::Euclidean:
      return optim::euclideanObjective(r.normalized, objective.euclidean);
    case ObjectiveKind::MinMax:
      return optim::minMaxObjective(r.normalized, baseline);
    case ObjectiveKind::Weighted:
      return optim::weightedObjective(r.normalized, baseline, objective.weights);
    case ObjectiveKind::Pareto:
      throw std::invalid_argument("objective: a pareto objective needs the baseline's design");
  }
  return kFailedObjective;
}

double objectiveOf(const DesignResult& r, const ObjectiveSpec& objective,
                   const DesignResult& baseline) {
  if (objective.kind != ObjectiveKind::Pareto)
    return objectiveOf(r, objective, baseline.normalized);
  return paretoObjectives(r, objective, baseline).front();
}

std::array<double, 6> reductionPercent(const loads::LoadVector& normalized,
                                       const loads::LoadVector& baseline) {
  std::array<double, 6> out{};
  for (std::size_t i = 0; i < 6; ++i)
    out[i] = baseline[i] > 0.0 ? 100.0 * (1.0 - normalized[i] / baseline[i]) : 0.0;
  return out;
}

}  // namespace rotorstudio::study
