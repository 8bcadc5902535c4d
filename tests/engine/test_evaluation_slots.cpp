// EvaluationSlots and SlotEvaluations: batches evaluated at once on their own threads never run
// more evaluations together than the slots allow, and each candidate is evaluated exactly once.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <memory>
#include <optional>
#include <thread>
#include <vector>

#include "rotorstudio/study/evaluation_slots.hpp"

using rotorstudio::study::EvaluationSlots;
using rotorstudio::study::SlotEvaluations;

namespace {

// A batch of `size` candidates taken in order.
struct Batch {
  explicit Batch(std::size_t size) : evaluated(size) {}
  std::atomic<std::size_t> next = 0;
  std::vector<std::atomic<int>> evaluated;
  std::optional<std::size_t> take() {
    const std::size_t k = next++;
    return k < evaluated.size() ? std::optional<std::size_t>(k) : std::nullopt;
  }
  bool nothingLeft() const { return next.load() >= evaluated.size(); }
};

}  // namespace

TEST(EvaluationSlots, BatchesAtOnceShareTheSlotsAndEvaluateEachCandidateOnce) {
  EvaluationSlots slots(2);
  std::atomic<int> running = 0, most = 0;
  std::vector<std::unique_ptr<Batch>> batches;
  for (int b = 0; b < 3; ++b)
    batches.push_back(std::make_unique<Batch>(7));
  std::vector<std::size_t> counts(batches.size());
  {
    std::vector<std::jthread> callers;
    for (std::size_t b = 0; b < batches.size(); ++b) {
      callers.emplace_back([&, b] {
        Batch& batch = *batches[b];
        counts[b] = SlotEvaluations(
                        slots, 3, [&] { return batch.take(); }, [&] { return batch.nothingLeft(); },
                        [&](std::size_t k) {
                          const int now = ++running;
                          int seen = most.load();
                          while (now > seen && !most.compare_exchange_weak(seen, now)) {
                          }
                          std::this_thread::sleep_for(std::chrono::milliseconds(2));
                          --running;
                          ++batch.evaluated[k];
                        })
                        .finish();
      });
    }
  }
  EXPECT_LE(most.load(), 2);
  EXPECT_EQ(most.load(), 2);  // both slots were used
  for (std::size_t b = 0; b < batches.size(); ++b) {
    EXPECT_EQ(counts[b], 7u);
    for (const std::atomic<int>& n : batches[b]->evaluated)
      EXPECT_EQ(n.load(), 1);
  }
}

TEST(EvaluationSlots, WideningLetsMoreEvaluationsRunAtOnce) {
  EvaluationSlots slots(1);
  slots.widen(3);
  slots.widen(2);  // never narrows
  const auto never = [] { return false; };
  EXPECT_TRUE(slots.acquire(never));
  EXPECT_TRUE(slots.acquire(never));
  EXPECT_TRUE(slots.acquire(never));
  EXPECT_FALSE(slots.acquire([] { return true; }));  // full, and nothing left to wait for
  slots.release();
  EXPECT_TRUE(slots.acquire([] { return true; }));
}
