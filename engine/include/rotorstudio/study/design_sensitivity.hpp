#pragma once
// The sensitivities of a design's 4/rev hub loads and of the study objectives to the four design
// variables (docs/model.md section 9): central differences on evaluations warm-started from the
// design's own solution, each with the step h and again with h / 2 (step halving), whose
// difference estimates the error of the first: the truncation error of a central difference
// falls by 4 when the step halves, the error of the evaluations' convergence doubles.
#include <array>
#include <vector>

#include "rotorstudio/aeroelastic/rotor_evaluation.hpp"
#include "rotorstudio/loads/load_vector.hpp"
#include "rotorstudio/model/rotor_spec.hpp"
#include "rotorstudio/study/design_result.hpp"

namespace rotorstudio::study {

// One derivative by central differences with step h and with step h / 2.
struct Derivative {
  double h = 0.0, half = 0.0;
};

struct VariableSensitivity {
  double value = 0.0;                 // the design's value of the variable (model units)
  double step = 0.0;                  // h, model units
  std::array<Derivative, 6> loads{};  // d(normalised 4/rev Fx .. Mz) / d(variable)
  Derivative euclidean, minmax;       // of the objectives (minmax against the baseline's loads)
};

struct DesignSensitivities {
  DesignResult design;                             // the design's own evaluation
  double relative_step = 0.0;                      // h over the variable's value
  std::array<VariableSensitivity, 4> variables{};  // EIy, EIz, GJ, mass (kDesignVariableNames)
};

// The relative step that balances the central difference's truncation error (h^2) against the
// evaluations' own error over h: the cube root of the trim's tolerance (1e-8 of the weight, the
// loads' convergence; the FET converges to 1e-8 too), 2.15e-3. On the shipped rotor the
// derivatives with this step and with its half agree to 1e-4 where steps of 4e-3 and 1e-2
// disagree by up to 4 % (the lag stiffness's).
double defaultRelativeStep();

// The min-max objective is not differentiable where two loads tie for its maximum (at the
// baseline, all six do): its one-sided derivatives differ there, and its central difference is
// their mean.
// The sensitivities at design `x` of `rotor` (the model: blade, flight condition, analysis
// settings), the min-max objective against `baseline_normalized`. Throws std::runtime_error
// naming the evaluation that does not converge (the design itself or a perturbed one), and
// InputError for a design the model refuses.
// `centre`, if given, is the design's own evaluation from rest (evaluateRotor of `rotor` with `x`
// applied, default options), which the caller may already hold (the baseline's, when x is the
// baseline); it is then not evaluated again.
DesignSensitivities designSensitivities(const model::RotorSpec& rotor, const model::DesignVector& x,
                                        const loads::LoadVector& baseline_normalized,
                                        double relative_step = defaultRelativeStep(),
                                        const aeroelastic::Evaluation* centre = nullptr);

}  // namespace rotorstudio::study
