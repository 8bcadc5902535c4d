#pragma once
// SharedThreadsDistributor: the batches of several runs that go on at once in one process
// (`reproduce`'s independent runs without MPI) evaluated on one budget of threads: each batch on
// up to its study's `threads` threads, and at most `threads` evaluations at once over all of
// them (EvaluationSlots). While one run waits for its generation's slowest candidate, another
// run's candidates take the free cores. Results are those of the run alone
// (candidate_distributor.hpp).
#include <memory>
#include <string>

#include "rotorstudio/study/candidate_distributor.hpp"
#include "rotorstudio/study/evaluation_slots.hpp"

namespace rotorstudio::study {

class SharedThreadsDistributor final : public CandidateDistributor {
 public:
  explicit SharedThreadsDistributor(int threads) : slots_(threads) {}

  void prepare(const StudySpec&, const std::string&) override {}
  // Thread-safe.
  std::vector<std::optional<DesignResult>> evaluate(const StudySpec& study,
                                                    const std::string& model_key,
                                                    std::span<const model::DesignVector> designs,
                                                    const LocalEvaluation& local,
                                                    std::stop_token stop) override;

 private:
  EvaluationSlots slots_;
};

}  // namespace rotorstudio::study
