#pragma once
// RunsChange: what changed in a session's runs between two reads of them (the window following
// a run another process writes): the runs that gained generations or appeared, those that
// ended (were running and are not any more: completed, stopped, stalled, failed, or
// interrupted when their process is gone), and whether any run is still running.
#include <vector>

#include "rotorstudio/database/session.hpp"

namespace rotorstudio::ui {

struct RunsChange {
  std::vector<long long> advanced;         // new runs, and runs with a later last generation
  std::vector<database::RunRecord> ended;  // as read now
  bool running = false;                    // a run of `now` is running
};

RunsChange compareRuns(const std::vector<database::RunRecord>& before,
                       const std::vector<database::RunRecord>& now);

}  // namespace rotorstudio::ui
