#pragma once
// DesignResult: what a study keeps of one aeroelastic evaluation of a design (the evaluation
// cache's entry, and a row of the session database's evaluations): convergence, trim, steady and
// normalised Nb/rev hub loads, cost. The objective is not part of it: it depends on the study's
// objective and baseline and is computed from the loads (objectiveOf).
#include <array>
#include <cstddef>
#include <limits>
#include <string>

#include "rotorstudio/aeroelastic/rotor_evaluation.hpp"
#include "rotorstudio/loads/load_vector.hpp"
#include "rotorstudio/model/design_vector.hpp"
#include "rotorstudio/study/study_spec.hpp"

namespace rotorstudio::study {

struct DesignResult {
  model::DesignVector design;
  bool converged = false;
  std::string failure;             // why not, when not converged
  loads::LoadVector normalized{};  // 4/rev amplitudes over thrust and torque (the objectives' f)
  loads::LoadVector steady{};      // mean fixed-frame hub loads, model units
  aeroelastic::TrimSummary trim;
  int trim_iterations = 0;
  int response_solves = 0;
  double wall_ms = 0.0;
};

// A trim summary as 16 numbers, the order sessions store and workers send it in: theta0,
// theta1c, theta1s, alpha_s, phi_s, T_tr, CT, beta0, beta1c, beta1s, residual x 6.
inline constexpr std::size_t kTrimValues = 16;
std::array<double, kTrimValues> trimValues(const aeroelastic::TrimSummary& t);
aeroelastic::TrimSummary trimFromValues(const std::array<double, kTrimValues>& v);

// The result of an evaluation (failed unless it converged with finite, positive loads).
DesignResult toDesignResult(const model::DesignVector& x, const aeroelastic::Evaluation& e);

// The study objective of a result: +infinity when it did not converge (docs/model.md section 9).
// `baseline` holds the baseline's normalised loads (min-max and weighted objectives). A pareto
// objective needs the baseline's design as well: std::invalid_argument, use the overload below.
double objectiveOf(const DesignResult& r, const ObjectiveSpec& objective,
                   const loads::LoadVector& baseline);
// The same against the baseline's result; a pareto objective's is its first objective
// (pareto_objectives.hpp), what the single-objective columns of a run show.
double objectiveOf(const DesignResult& r, const ObjectiveSpec& objective,
                   const DesignResult& baseline);

// 100 (1 - f_i / f_i,baseline) for each load: positive is a reduction.
std::array<double, 6> reductionPercent(const loads::LoadVector& normalized,
                                       const loads::LoadVector& baseline);

inline constexpr double kFailedObjective = std::numeric_limits<double>::infinity();

}  // namespace rotorstudio::study
