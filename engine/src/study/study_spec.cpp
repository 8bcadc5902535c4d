#include "rotorstudio/study/study_spec.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "rotorstudio/input_error.hpp"
#include "rotorstudio/model/rotor_file.hpp"

namespace rotorstudio::study {

namespace {
constexpr double kInfinity = std::numeric_limits<double>::infinity();
}  // namespace

std::array<VariableSpec, 4> paperBounds(const model::DesignVector& baseline) {
  const auto b = baseline.asArray();
  std::array<VariableSpec, 4> v;
  for (std::size_t k = 0; k < 4; ++k) {
    const double limit = k < 3 ? 0.3 : 0.2;  // Murugan & Ganguli section 6
    v[k] = {true, b[k] * (1.0 - limit), b[k] * (1.0 + limit)};
  }
  return v;
}

StudySpec conditionStudy(const StudySpec& study, std::size_t c) {
  if (study.conditions.empty())
    return study;
  StudySpec out = study;
  out.rotor.flight.advance_ratio = study.conditions.at(c).advance_ratio;
  out.rotor.flight.ct_over_sigma = study.conditions.at(c).ct_over_sigma;
  out.conditions.clear();
  out.constraints = {};
  return out;
}

double combineConditions(const StudySpec& study, const std::vector<double>& objectives,
                         const std::vector<double>& baseline_objectives) {
  if (objectives.size() < 2)
    return objectives.empty() ? kInfinity : objectives.front();
  double sum = 0.0, worst = 0.0;
  for (std::size_t c = 0; c < objectives.size(); ++c) {
    if (!(objectives[c] < kInfinity))
      return kInfinity;
    const double relative = objectives[c] / baseline_objectives[c];
    sum += study.conditions[c].weight * relative;
    worst = std::max(worst, relative);
  }
  return study.combine == ConditionCombination::Worst ? worst : sum;
}

std::size_t evaluationBudget(const StudySpec& s) {
  const auto population = static_cast<std::size_t>(s.ga.population);
  const auto generations = static_cast<std::size_t>(s.ga.generations);
  if (s.optimizer != optim::OptimizerKind::PaperGa)
    return population * (generations + 1);
  return population + generations * static_cast<std::size_t>(s.ga.pairsPerGeneration()) *
                          static_cast<std::size_t>(s.ga.offspringPerPair());
}

void switchOptimizer(StudySpec& s, optim::OptimizerKind kind) {
  const std::size_t budget = evaluationBudget(s);
  const auto population = static_cast<std::size_t>(s.ga.population);
  s.optimizer = kind;
  if (kind != optim::OptimizerKind::PaperGa) {
    s.ga.generations = budget > population ? static_cast<int>(budget / population) - 1 : 0;
    return;
  }
  const auto per_generation = static_cast<std::size_t>(s.ga.pairsPerGeneration()) *
                              static_cast<std::size_t>(s.ga.offspringPerPair());
  s.ga.generations =
      budget > population ? static_cast<int>((budget - population) / per_generation) : 0;
}

std::string settingsName(const StudySpec& s) {
  constexpr std::array<const char*, 4> kObjectives = {"Euclidean", "min-max", "weighted", "pareto"};
  constexpr std::array<const char*, 3> kInflows = {"uniform", "linear (Drees)", "free-wake"};
  constexpr std::array<const char*, 2> kAerodynamics = {"quasi-steady", "unsteady"};
  constexpr std::array<const char*, 4> kOptimizers = {"", ", CMA-ES", ", DE",
                                                      ", NSGA-II"};  // GA: unnamed
  const auto& a = s.rotor.analysis;
  std::string conditions;
  if (s.conditions.size() > 1) {
    conditions = (s.combine == ConditionCombination::Worst ? " (worst of " : " (weighted sum of ") +
                 std::to_string(s.conditions.size()) + " flight conditions)";
  }
  return std::string(kObjectives.at(static_cast<std::size_t>(s.objective.kind))) + " objective" +
         conditions + ", " + kInflows.at(static_cast<std::size_t>(a.inflow)) + " inflow, " +
         kAerodynamics.at(static_cast<std::size_t>(a.aerodynamics)) + " aerodynamics" +
         kOptimizers.at(static_cast<std::size_t>(s.optimizer)) +
         (s.constraints.any() ? ", constrained" : "");
}

void validateStudy(const StudySpec& s, const std::string& source) {
  model::validateRotor(s.rotor, source);
  bool any_active = false;
  for (std::size_t k = 0; k < 4; ++k) {
    const VariableSpec& v = s.variables[k];
    const std::string key = std::string("variables.") + model::kDesignVariableNames[k];
    if (!std::isfinite(v.lower) || !std::isfinite(v.upper) || v.lower <= 0.0 || v.upper <= 0.0)
      throw InputError(source, key, "bounds must be finite and positive");
    if (v.lower > v.upper)
      throw InputError(source, key, "lower bound exceeds the upper bound");
    any_active = any_active || v.active;
  }
  if (!any_active)
    throw InputError(source, "variables", "no design variable is active");
  const auto nonNegative = [&](double w, const char* key) {
    if (!std::isfinite(w) || w < 0.0)
      throw InputError(source, key, "weights must be finite and non-negative");
  };
  const ObjectiveSpec& o = s.objective;
  if (o.kind == ObjectiveKind::Euclidean) {
    nonNegative(o.euclidean.force_weight, "objective.weights");
    nonNegative(o.euclidean.moment_weight, "objective.weights");
    if (o.euclidean.force_weight + o.euclidean.moment_weight == 0.0)
      throw InputError(source, "objective.weights", "at least one weight must be positive");
    for (const double u : o.euclidean.utopia) {
      if (!std::isfinite(u) || u < 0.0)
        throw InputError(source, "objective.utopia", "must be finite and non-negative");
    }
  } else if (o.kind == ObjectiveKind::Weighted) {
    double sum = 0.0;
    for (const double w : o.weights) {
      nonNegative(w, "objective.weights");
      sum += w;
    }
    if (sum == 0.0)
      throw InputError(source, "objective.weights", "at least one weight must be positive");
  }
  const bool pareto = o.kind == ObjectiveKind::Pareto;
  if (pareto != (s.optimizer == optim::OptimizerKind::Nsga2)) {
    if (pareto)
      throw InputError(source, "optimizer.kind",
                       "a pareto objective needs the multi-objective optimizer \"nsga2\"");
    throw InputError(source, "objective.kind",
                     "nsga2 is multi-objective: it needs a pareto objective (\"kind\": "
                     "\"pareto\")");
  }
  if (pareto) {
    if (o.pareto.size() < 2 || o.pareto.size() > 3)
      throw InputError(source, "objective.objectives",
                       "expected two or three objectives, got " + std::to_string(o.pareto.size()));
    for (std::size_t i = 0; i < o.pareto.size(); ++i) {
      if (o.pareto[i] >= kParetoObjectiveCount)
        throw InputError(source, "objective.objectives", "an unknown objective");
      for (std::size_t j = 0; j < i; ++j) {
        if (o.pareto[j] == o.pareto[i])
          throw InputError(
              source, "objective.objectives",
              std::string("\"") + kParetoObjectiveNames[o.pareto[i]] + "\" is listed twice");
      }
    }
  }
  try {
    s.ga.validate();
  } catch (const std::invalid_argument& e) {
    throw InputError(source, "ga", e.what());
  }
  if (s.optimizer != optim::OptimizerKind::PaperGa) {
    try {
      optim::validatePagmoSettings(s.optimizer, s.ga, s.pagmo);
    } catch (const std::invalid_argument& e) {
      throw InputError(source, "optimizer", e.what());
    }
  }
  if (s.threads < 1 || s.threads > 256)
    throw InputError(source, "ga.threads", "must be in [1, 256]");
  if (s.budget.response_iterations < 0)
    throw InputError(source, "budget.response_iterations", "must be non-negative (0: no cap)");
  if (!std::isfinite(s.budget.wall_s) || s.budget.wall_s < 0.0)
    throw InputError(source, "budget.wall_s", "must be finite and non-negative (0: no cap)");
  validateConstraints(s.constraints, source);
  if (s.conditions.size() > 8)
    throw InputError(source, "conditions", "at most 8 flight conditions");
  if (!s.conditions.empty() && s.objective.kind == ObjectiveKind::Pareto)
    throw InputError(source, "conditions", "a pareto objective runs at the rotor's own condition");
  bool weighted = s.conditions.empty();
  for (std::size_t c = 0; c < s.conditions.size(); ++c) {
    const ConditionSpec& k = s.conditions[c];
    const std::string key = "conditions[" + std::to_string(c) + "].";
    if (!std::isfinite(k.advance_ratio) || k.advance_ratio < 0.0 || k.advance_ratio > 0.6)
      throw InputError(source, key + "advance_ratio", "must lie in [0, 0.6]");
    if (!std::isfinite(k.ct_over_sigma) || !(k.ct_over_sigma > 0.0) || k.ct_over_sigma > 0.2)
      throw InputError(source, key + "ct_over_sigma", "must lie in (0, 0.2]");
    if (!std::isfinite(k.weight) || k.weight < 0.0)
      throw InputError(source, key + "weight", "must be finite and non-negative");
    weighted = weighted || k.weight > 0.0;
  }
  if (!weighted)
    throw InputError(source, "conditions", "every weight is zero: give one condition a weight");
}

}  // namespace rotorstudio::study
