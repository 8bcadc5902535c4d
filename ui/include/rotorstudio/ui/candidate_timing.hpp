#pragma once
// CandidateTiming: the measured evaluation times of a run's candidates so far (each result's
// wall_ms), for the time-left estimate (progress_text.hpp). A worker adds every generation's
// batch as it completes.
#include <cstddef>
#include <vector>

#include "rotorstudio/model/design_vector.hpp"
#include "rotorstudio/study/design_result.hpp"

namespace rotorstudio::ui {

struct CandidateTiming {
  std::size_t count = 0;  // candidates timed
  double seconds = 0.0;   // the sum of their wall times

  // Adds the results of a batch that carry a time, except the baseline's: it is computed cold
  // before the run (several times a warm candidate) and reused from the cache.
  void add(const std::vector<study::DesignResult>& batch, const model::DesignVector& baseline);
  // Seconds per candidate (0 before any was timed).
  double mean() const;
};

}  // namespace rotorstudio::ui
