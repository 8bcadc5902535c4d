#pragma once
// Running a study into a session (session.hpp): the CLI's `optimize --db` and the GUI's runs.
//
// A run writes its row first (status "running"), then one transaction per generation (the
// generation, its individuals and its batch's evaluations), the azimuthal responses of the
// baseline and of every new best design, and finally its status. Resume is a replay: the run
// starts again from generation 0 with every stored evaluation in the cache, so the GA, which is
// bit-reproducible, retraces the stored generations without computing them and continues from
// there; the final result is that of an uninterrupted run with the same seed (docs/validation.md
// item 21), whether the run was killed, stopped, or finished and is now extended.
#include <optional>
#include <stop_token>

#include "rotorstudio/database/session.hpp"
#include "rotorstudio/study/study_runner.hpp"

namespace rotorstudio::database {

struct RunOutcome {
  long long run_id = 0;
  study::StudyResult result;
};

RunOutcome startRun(Session& session, const study::StudySpec& spec,
                    const study::StudyObserver& observe = {}, std::stop_token stop = {});

// Continues run `run_id`; `generations` (if given, not below the stored setting) extends it and
// `threads` changes how many evaluations run in parallel (results do not depend on it). The
// run's computed count and wall time are totals: what it had stored plus this continuation's
// (the result returned says the same).
RunOutcome resumeRun(Session& session, long long run_id, std::optional<int> generations,
                     std::optional<int> threads, const study::StudyObserver& observe = {},
                     std::stop_token stop = {});

}  // namespace rotorstudio::database
