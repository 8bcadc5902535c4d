#pragma once
// EvaluationSlots: how many candidate evaluations this process runs at once, shared by every run
// that evaluates batches at the same time (`reproduce`'s independent runs), so that several runs
// together keep `capacity` cores busy without oversubscribing them. SlotEvaluations: a batch's
// candidates evaluated on its own threads, each evaluation holding one slot.
#include <condition_variable>
#include <cstddef>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace rotorstudio::study {

class EvaluationSlots {
 public:
  explicit EvaluationSlots(int capacity = 1);
  // At least `capacity` slots from now on.
  void widen(int capacity);
  // Waits for a free slot and takes it; false, without one, once `nothing_left()` holds (asked
  // again every few milliseconds while waiting: another thread or rank may take the batch's last
  // candidates meanwhile).
  bool acquire(const std::function<bool()>& nothing_left);
  void release();

 private:
  std::mutex mutex_;
  std::condition_variable freed_;
  int capacity_;
  int running_ = 0;
};

class SlotEvaluations {
 public:
  // The next candidate of the batch to evaluate here, or nullopt when none is left.
  using Take = std::function<std::optional<std::size_t>()>;

  // Starts `threads` threads that, slot by slot, take a candidate and `evaluate` it, until
  // `take` gives none or `nothing_left` holds while they wait for a slot.
  SlotEvaluations(EvaluationSlots& slots, int threads, Take take,
                  std::function<bool()> nothing_left, std::function<void(std::size_t)> evaluate);
  ~SlotEvaluations();  // finish()
  SlotEvaluations(const SlotEvaluations&) = delete;
  SlotEvaluations& operator=(const SlotEvaluations&) = delete;

  // Waits for the threads; how many candidates they evaluated.
  std::size_t finish();

 private:
  std::vector<std::jthread> threads_;
  std::vector<std::size_t> counts_;  // per thread
};

}  // namespace rotorstudio::study
