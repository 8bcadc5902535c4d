#include "rotorstudio/study/shared_threads_distributor.hpp"

#include <algorithm>
#include <atomic>

namespace rotorstudio::study {

std::vector<std::optional<DesignResult>> SharedThreadsDistributor::evaluate(
    const StudySpec& study, const std::string&, std::span<const model::DesignVector> designs,
    const LocalEvaluation& local, std::stop_token stop) {
  std::vector<std::optional<DesignResult>> results(designs.size());
  std::atomic<std::size_t> next = 0;
  const auto nothing_left = [&] { return next.load() >= designs.size() || stop.stop_requested(); };
  const auto take = [&]() -> std::optional<std::size_t> {
    if (stop.stop_requested())
      return std::nullopt;
    const std::size_t k = next++;
    return k < designs.size() ? std::optional<std::size_t>(k) : std::nullopt;
  };
  const int threads =
      std::clamp(study.threads, 1, static_cast<int>(std::max<std::size_t>(1, designs.size())));
  SlotEvaluations(slots_, threads, take, nothing_left, [&](std::size_t k) {
    results[k] = local(designs[k]);
  }).finish();
  return results;
}

}  // namespace rotorstudio::study
