#pragma once
// StudyService: runs a study's optimization into a RunRecorder (a session database), for the
// CLI's `optimize --db`, `reproduce` and the GUI's runs alike.
//
// A run records its row first, then the baseline's azimuthal responses and loads, then one
// record per generation (its individuals and its batch's evaluations) with the responses of every
// new best design, and finally its status; a run that cannot go on (the baseline does not
// converge, the store cannot be written) is recorded as failed with the reason before the
// exception goes on. Resume is a replay: the run starts again from generation 0 with every
// stored evaluation in the cache, so the optimizer, which is reproducible, retraces the stored
// generations without computing them and continues from there; the result is that of an
// uninterrupted run with the same seed (docs/validation.md item 21), whether the run was killed,
// stopped, or finished and is now extended.
#include <functional>
#include <memory>
#include <optional>
#include <stop_token>
#include <string>
#include <utility>

#include "rotorstudio/study/run_recorder.hpp"
#include "rotorstudio/study/study_runner.hpp"

namespace rotorstudio::study {

struct RunOutcome {
  long long run_id = 0;
  StudyResult result;
};

// What a caller hears of a run as it goes (each optional).
struct RunCallbacks {
  RunCallbacks() = default;
  // Only the generations heard (the CLI's progress lines).
  RunCallbacks(StudyObserver on_generation) : generation(std::move(on_generation)) {}

  // Once the run's id is known, before anything is evaluated.
  std::function<void(long long run_id)> started;
  // Every response recorded ("baseline", "best of generation N"), before the generation's own
  // callback.
  std::function<void(const std::string& label, const aeroelastic::Evaluation& evaluation)> response;
  StudyObserver generation;  // after every recorded generation
};

class StudyService {
 public:
  // With a distributor, the runs' candidates are spread over its helpers too (StudyRunner::
  // distributeWith); the results are the same.
  explicit StudyService(RunRecorder& recorder,
                        std::shared_ptr<CandidateDistributor> distributor = nullptr)
      : recorder_(recorder), distributor_(std::move(distributor)) {}

  RunOutcome start(const StudySpec& spec, const RunCallbacks& callbacks = {},
                   std::stop_token stop = {});
  // Continues run `run_id`; `generations` (if given, not below the stored setting: InputError)
  // extends it and `threads` changes how many evaluations run in parallel (results do not
  // depend on it). The run's computed count and wall time are totals: what it had recorded plus
  // this continuation's. A run recorded with another model or engine version is refused
  // (InputError naming the store and the run): it cannot be replayed exactly.
  RunOutcome resume(long long run_id, std::optional<int> generations, std::optional<int> threads,
                    const RunCallbacks& callbacks = {}, std::stop_token stop = {});

 private:
  RunOutcome record(long long id, StudyRunner& runner, const RunCallbacks& callbacks,
                    std::stop_token stop, const RecordedRun& earlier);

  RunRecorder& recorder_;
  std::shared_ptr<CandidateDistributor> distributor_;
};

}  // namespace rotorstudio::study
