#pragma once
// CandidateDistributor: evaluates a batch of a study's candidates with the help of other
// processes (an MPI job's worker ranks, distributed/), beneath StudyRunner. The runner hands it
// the distinct designs of a batch that its cache does not hold; the distributor returns one
// result per design, each exactly what the runner's own evaluation would give (the helpers
// evaluate with the same study, warm-started from the same baseline solution: docs/model.md
// section 9), so that a run is bit-identical however its evaluations are spread.
#include <functional>
#include <optional>
#include <span>
#include <stop_token>
#include <string>
#include <vector>

#include "rotorstudio/study/design_result.hpp"
#include "rotorstudio/study/study_spec.hpp"

namespace rotorstudio::study {

class CandidateDistributor {
 public:
  // One design evaluated in this process (nullopt: cancelled by the run's stop).
  using LocalEvaluation = std::function<std::optional<DesignResult>(const model::DesignVector&)>;

  virtual ~CandidateDistributor() = default;

  // A run of `study` (model `model_key`) starts: the helpers can prepare for it (evaluate their
  // baseline) while this process evaluates its own.
  virtual void prepare(const StudySpec& study, const std::string& model_key) = 0;

  // Each of `designs` evaluated once, here by `local` (on up to study.threads threads at a time)
  // or by a helper. Slot i holds design i's result, or nullopt if it was not evaluated because a
  // stop was requested on `stop`. Throws std::runtime_error naming the helper if one cannot
  // evaluate (its study refused, its baseline failed).
  virtual std::vector<std::optional<DesignResult>> evaluate(
      const StudySpec& study, const std::string& model_key,
      std::span<const model::DesignVector> designs, const LocalEvaluation& local,
      std::stop_token stop) = 0;
};

}  // namespace rotorstudio::study
