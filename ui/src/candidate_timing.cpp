#include "rotorstudio/ui/candidate_timing.hpp"

namespace rotorstudio::ui {

void CandidateTiming::add(const std::vector<study::DesignResult>& batch,
                          const model::DesignVector& baseline) {
  for (const study::DesignResult& r : batch) {
    if (r.wall_ms > 0.0 && !(r.design == baseline)) {
      ++count;
      seconds += r.wall_ms / 1000.0;
    }
  }
}

double CandidateTiming::mean() const {
  return count > 0 ? seconds / static_cast<double>(count) : 0.0;
}

}  // namespace rotorstudio::ui
