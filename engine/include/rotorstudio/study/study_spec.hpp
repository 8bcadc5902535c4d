#pragma once
// StudySpec: one optimization study (the study file of docs/interfaces.md, `rotorstudio.study/1`):
// the rotor with its numerical model, the four design variables of the paper's Eq. 14 with
// their absolute bounds, the vibration objective and the genetic algorithm's settings.
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "rotorstudio/model/design_vector.hpp"
#include "rotorstudio/model/rotor_spec.hpp"
#include "rotorstudio/optim/genetic_algorithm.hpp"
#include "rotorstudio/optim/objectives.hpp"
#include "rotorstudio/optim/pagmo_optimizers.hpp"
#include "rotorstudio/study/design_constraints.hpp"

namespace rotorstudio::study {

// One design variable: optimized (active) within [lower, upper], or fixed at the rotor's
// baseline value. Bounds are absolute, in model units (docs/model.md section 1).
struct VariableSpec {
  bool active = true;
  double lower = 0.0;
  double upper = 0.0;
  bool operator==(const VariableSpec&) const = default;
};

enum class ObjectiveKind { Euclidean, MinMax, Weighted, Pareto };
inline constexpr std::array<const char*, 4> kObjectiveNames = {"euclidean", "minmax", "weighted",
                                                               "pareto"};

// The objectives a pareto objective trades against each other, each normalised by the baseline's
// value (pareto_objectives.hpp): the six 4/rev hub loads (loads::kLoadNames), the Euclidean and
// min-max objectives, and the blade mass.
inline constexpr std::size_t kParetoObjectiveCount = 9;
inline constexpr std::array<const char*, kParetoObjectiveCount> kParetoObjectiveNames = {
    "Fx", "Fy", "Fz", "Mx", "My", "Mz", "euclidean", "minmax", "mass"};

// The vibration objective (docs/model.md section 8; objectives.hpp): Euclidean with its two weights
// and utopia point, min-max against the baseline, a weighted sum of the loads relative to the
// baseline with one weight per load, or a pareto objective: two or three of
// kParetoObjectiveNames (indices in `pareto`), minimised together by NSGA-II (the Euclidean one
// with `euclidean`'s weights and utopia).
struct ObjectiveSpec {
  ObjectiveKind kind = ObjectiveKind::MinMax;
  optim::EuclideanSettings euclidean;
  std::array<double, 6> weights{1.0, 1.0, 1.0, 1.0, 1.0, 1.0};
  std::vector<std::size_t> pareto;
};

// The budget of each evaluation of the study (aeroelastic::EvaluationBudget, whose stop is the
// run's): a candidate beyond it is a failed candidate with that reason. The study file's
// "budget" object: "response_iterations" (an integer, 0: no cap) and "wall_s" (seconds, 0: no
// cap). The iteration cap is deterministic; a wall-clock cap makes a run's results depend on
// the machine's speed where it bites, so none is set by default.
struct EvaluationBudgetSpec {
  // FET iterations over an evaluation's response solves: 9 times the most that a point of
  // tests/slow/test_convergence_sweep.cpp takes from rest (109; the baseline 15, the free-wake
  // baseline 78, a trim failing after 40 iterations at stiffness 100 took 236 in 1.3 s).
  int response_iterations = 1000;
  double wall_s = 0.0;
  bool operator==(const EvaluationBudgetSpec&) const = default;
};

// One flight condition of a study's objective (the study file's "conditions"): the rotor's
// flight condition at this advance ratio and CT/sigma, and the weight of its objective.
struct ConditionSpec {
  double advance_ratio = 0.3;
  double ct_over_sigma = 0.07;
  double weight = 1.0;
  bool operator==(const ConditionSpec&) const = default;
};

// How a study's objective combines its conditions' (each over the baseline's at that condition):
// their weighted sum, or the worst (the largest) of them, weights aside.
enum class ConditionCombination { WeightedSum, Worst };
inline constexpr std::array<const char*, 2> kConditionCombinationNames = {"weighted_sum", "worst"};

struct StudySpec {
  std::string name;
  model::RotorSpec rotor;                   // the study's model settings applied
  std::array<VariableSpec, 4> variables{};  // EIy, EIz, GJ, mass (kDesignVariableNames)
  ObjectiveSpec objective;
  // The optimizer: the paper's GA (its settings in `ga`), or a pagmo optimizer with population,
  // generations, stall_generations and seed from `ga` and its own settings in `pagmo` (NSGA-II,
  // with a pareto objective only: pagmo.nsga2).
  optim::OptimizerKind optimizer = optim::OptimizerKind::PaperGa;
  optim::GaSettings ga;
  optim::PagmoSettings pagmo;
  int threads = 1;  // evaluations in parallel; results do not depend on it
  EvaluationBudgetSpec budget;
  // Design constraints (design_constraints.hpp; none by default): the optimizers rank feasible
  // designs first.
  ConstraintsSpec constraints;
  // The flight conditions of the objective (none: the rotor's own alone, as the paper's studies
  // are). The first is the study's primary condition: its loads are the ones a run reports,
  // stores as its best's and checks the trim constraints on. With two or more, a design's
  // objective is combineConditions of its objective at each over the baseline's there.
  std::vector<ConditionSpec> conditions;
  ConditionCombination combine = ConditionCombination::WeightedSum;

  // The rotor's baseline design X_b (model::baselineDesign).
  model::DesignVector baseline() const { return model::baselineDesign(rotor); }
};

// The study at condition `c` of its conditions alone: the rotor's flight condition at that
// advance ratio and CT/sigma, no conditions and no constraints (what evaluates that condition's
// candidates). The study itself when it has no conditions.
StudySpec conditionStudy(const StudySpec& study, std::size_t c);

// A design's objective over the study's conditions from its objective J_c and the baseline's
// J_c,b at each: with fewer than two conditions J_0 itself (the study's own objective, unscaled);
// otherwise sum_c w_c J_c / J_c,b (WeightedSum) or max_c J_c / J_c,b (Worst). +infinity when any
// J_c is (a condition that failed).
double combineConditions(const StudySpec& study, const std::vector<double>& objectives,
                         const std::vector<double>& baseline_objectives);

// The paper's move limits about a baseline: +-30 % for the three stiffnesses, +-20 % for the
// mass, all four active.
std::array<VariableSpec, 4> paperBounds(const model::DesignVector& baseline);

// The evaluations a run of the study sends when it runs to its end: the GA's population +
// generations x pairs x offspring per pair (GaSettings), a pagmo optimizer's population x
// (generations + 1).
std::size_t evaluationBudget(const StudySpec& study);

// The study run by `kind` instead, with its population and, as far as it goes, its budget of
// evaluations: as many generations of `kind` as fit in evaluationBudget(study) (case II's 1820 for
// the paper's GA: 90 generations of 20 for a pagmo optimizer). The settings are not validated.
void switchOptimizer(StudySpec& study, optim::OptimizerKind kind);

// A name that says what the study's settings are: "min-max objective, uniform inflow,
// quasi-steady aerodynamics" (the GUI names its runs so: a preset's name, such as case II's
// "... linear (Drees) inflow", would be wrong once its inflow is changed); a pagmo optimizer's
// name follows (", CMA-ES", ", DE"), the paper's GA is not named; several flight conditions
// follow the objective ("min-max objective (worst of 3 flight conditions), ..."), and a study
// with constraints ends with ", constrained".
std::string settingsName(const StudySpec& study);

// Checks what parsing enforces on a study built in code (for example after an edit in the GUI):
// the rotor (validateRotor), every bound finite and positive with lower <= upper, at least one
// active variable, the baseline inside the bounds of fixed variables irrelevant, weights finite
// and non-negative with one positive, GA settings (GaSettings::validate), a pagmo optimizer's
// settings (validatePagmoSettings, key "optimizer"), a pareto objective with two or three
// distinct names and run by nsga2, nsga2 with a pareto objective, threads in [1, 256], the
// budget's caps non-negative (the wall-clock cap finite), the constraints (validateConstraints)
// and the conditions (at most 8, each advance ratio in [0, 0.6], CT/sigma in (0, 0.2], weights
// finite and non-negative with one positive, none for a pareto objective). Throws
// InputError(source, key, problem).
void validateStudy(const StudySpec& study, const std::string& source);

}  // namespace rotorstudio::study
