#include "rotorstudio/study/evaluation_slots.hpp"

#include <algorithm>
#include <chrono>
#include <numeric>
#include <utility>

namespace rotorstudio::study {

namespace {

constexpr std::chrono::milliseconds kRecheck{5};

}  // namespace

EvaluationSlots::EvaluationSlots(int capacity) : capacity_(std::max(1, capacity)) {}

void EvaluationSlots::widen(int capacity) {
  {
    const std::lock_guard lock(mutex_);
    capacity_ = std::max(capacity_, capacity);
  }
  freed_.notify_all();
}

bool EvaluationSlots::acquire(const std::function<bool()>& nothing_left) {
  std::unique_lock lock(mutex_);
  while (running_ >= capacity_) {
    if (nothing_left())
      return false;
    freed_.wait_for(lock, kRecheck);
  }
  ++running_;
  return true;
}

void EvaluationSlots::release() {
  {
    const std::lock_guard lock(mutex_);
    --running_;
  }
  freed_.notify_one();
}

SlotEvaluations::SlotEvaluations(EvaluationSlots& slots, int threads, Take take,
                                 std::function<bool()> nothing_left,
                                 std::function<void(std::size_t)> evaluate)
    : counts_(static_cast<std::size_t>(std::max(0, threads)), 0) {
  for (std::size_t t = 0; t < counts_.size(); ++t) {
    threads_.emplace_back([&slots, take, nothing_left, evaluate, &count = counts_[t]] {
      while (slots.acquire(nothing_left)) {
        const std::optional<std::size_t> candidate = take();
        if (candidate) {
          evaluate(*candidate);
          ++count;
        }
        slots.release();
        if (!candidate)
          return;
      }
    });
  }
}

SlotEvaluations::~SlotEvaluations() {
  finish();
}

std::size_t SlotEvaluations::finish() {
  threads_.clear();
  return std::accumulate(counts_.begin(), counts_.end(), std::size_t{0});
}

}  // namespace rotorstudio::study
