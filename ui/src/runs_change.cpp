#include "rotorstudio/ui/runs_change.hpp"

#include <algorithm>

namespace rotorstudio::ui {

RunsChange compareRuns(const std::vector<database::RunRecord>& before,
                       const std::vector<database::RunRecord>& now) {
  RunsChange change;
  for (const database::RunRecord& run : now) {
    const auto was = std::find_if(before.begin(), before.end(),
                                  [&run](const database::RunRecord& r) { return r.id == run.id; });
    if (was == before.end() || run.last_generation != was->last_generation)
      change.advanced.push_back(run.id);
    if (was != before.end() && was->status == "running" && run.status != "running")
      change.ended.push_back(run);
    change.running = change.running || run.status == "running";
  }
  return change;
}

}  // namespace rotorstudio::ui
