#include "rotorstudio/aeroelastic/evaluation_budget.hpp"

#include <sstream>
#include <utility>

namespace rotorstudio::aeroelastic {

namespace {

std::string number(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

}  // namespace

BudgetMeter::BudgetMeter(EvaluationBudget budget)
    : budget_(std::move(budget)), start_(std::chrono::steady_clock::now()) {}

void BudgetMeter::charge() {
  if (budget_.stop.stop_requested())
    throw EvaluationCancelled();
  ++iterations_;
  if (budget_.response_iterations > 0 && iterations_ > budget_.response_iterations) {
    throw BudgetSpent("the evaluation's budget of " + std::to_string(budget_.response_iterations) +
                      " response iterations is spent");
  }
  if (budget_.wall_s > 0.0) {
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (elapsed > budget_.wall_s) {
      throw BudgetSpent("the evaluation's wall-clock cap of " + number(budget_.wall_s) +
                        " s is spent (after " + std::to_string(iterations_) +
                        " response iterations)");
    }
  }
}

}  // namespace rotorstudio::aeroelastic
