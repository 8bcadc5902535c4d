#pragma once
// The budget of one evaluation (docs/evaluation.md, "Budget"): a cap on its
// response iterations and on its wall-clock time, after which it is a failed evaluation with its
// reason, and a stop token whose stop cancels it (no result at all).
#include <chrono>
#include <exception>
#include <stop_token>
#include <string>

namespace rotorstudio::aeroelastic {

struct EvaluationBudget {
  // FET iterations (residual assemblies over the revolution) over all the evaluation's response
  // solves; 0: no cap. Deterministic: an evaluation that converges within it is unchanged.
  int response_iterations = 0;
  // Seconds of wall-clock time from the evaluation's start; 0: no cap. Where it bites, whether a
  // design converges depends on the machine's speed and load.
  double wall_s = 0.0;
  // A stop requested here cancels the evaluation at its next response iteration.
  std::stop_token stop;
};

// Thrown by evaluateRotor when EvaluationBudget::stop was requested during the evaluation: it has
// no result (a study discards it and computes the design again when resumed).
class EvaluationCancelled : public std::exception {
 public:
  const char* what() const noexcept override { return "the evaluation was cancelled"; }
};

// Thrown inside an evaluation whose budget is spent (BudgetMeter::charge); evaluateRotor turns it
// into a failed Evaluation with what() as its failure. Not a std::runtime_error, so that no
// solver inside takes it for a numerical failure of its own.
class BudgetSpent : public std::exception {
 public:
  explicit BudgetSpent(std::string reason) : reason_(std::move(reason)) {}
  const char* what() const noexcept override { return reason_.c_str(); }

 private:
  std::string reason_;
};

// One evaluation's spending of its budget, from its construction on.
class BudgetMeter {
 public:
  explicit BudgetMeter(EvaluationBudget budget);
  // Counts one response iteration. Throws EvaluationCancelled when the stop is requested, else
  // BudgetSpent when this iteration is beyond the cap or the wall-clock time is past the cap.
  void charge();
  int iterations() const { return iterations_; }

 private:
  EvaluationBudget budget_;
  std::chrono::steady_clock::time_point start_;
  int iterations_ = 0;
};

}  // namespace rotorstudio::aeroelastic
