// CaseRun's name and Reproduction's lookups (reproduction.hpp), apart from the runs so that the
// report can be tested on a reproduction built in code.
#include <stdexcept>
#include <string>

#include "reproduction.hpp"

namespace rotorstudio::cli {

std::string CaseRun::name() const {
  const std::string text = "seed " + std::to_string(seed);
  return optimizer == "paper_ga" ? text : optimizer + ", " + text;
}

const CaseRun& Reproduction::primary(int case_number) const {
  for (const CaseRun& r : runs) {
    if (r.case_number == case_number && r.primary)
      return r;
  }
  throw std::out_of_range("no primary run of case " + std::to_string(case_number));
}

const CaseRun& Reproduction::best(int case_number) const {
  const CaseRun* found = &primary(case_number);
  for (const CaseRun& r : runs) {
    if (r.case_number == case_number && r.best_objective < found->best_objective)
      found = &r;
  }
  return *found;
}

const CrossEvaluation& Reproduction::crossOf(const CaseRun& run, const std::string& inflow) const {
  for (const CrossEvaluation& c : cross) {
    if (c.from_run == run.run_id && c.inflow == inflow)
      return c;
  }
  throw std::out_of_range("no cross-evaluation of run " + std::to_string(run.run_id) + " with " +
                          inflow);
}

}  // namespace rotorstudio::cli
