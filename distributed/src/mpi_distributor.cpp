#include "rotorstudio/distributed/mpi_distributor.hpp"

#include <atomic>
#include <mutex>
#include <stdexcept>
#include <string_view>
#include <thread>
#include <vector>

#include "messages.hpp"
#include "rotorstudio/study/design_result_bytes.hpp"
#include "rotorstudio/study/study_file.hpp"

namespace rotorstudio::distributed {

namespace {

// The batch's candidates not yet handed out, taken by this process's threads and for the
// workers alike.
class CandidateQueue {
 public:
  CandidateQueue(std::size_t size, std::stop_token stop) : size_(size), stop_(std::move(stop)) {}
  // Up to `count` slots (none once all are taken or a stop is requested).
  std::vector<std::uint32_t> take(std::size_t count) {
    const std::lock_guard lock(mutex_);
    std::vector<std::uint32_t> slots;
    while (slots.size() < count && next_ < size_ && !stop_.stop_requested())
      slots.push_back(static_cast<std::uint32_t>(next_++));
    return slots;
  }
  // Hands out nothing more.
  void abandon() {
    const std::lock_guard lock(mutex_);
    next_ = size_;
  }
  bool exhausted() {
    const std::lock_guard lock(mutex_);
    return next_ >= size_ || stop_.stop_requested();
  }

 private:
  std::mutex mutex_;
  std::size_t next_ = 0;
  const std::size_t size_;
  const std::stop_token stop_;
};

// The key a study's evaluations depend on: the model, the candidates' budget, the threads.
std::string evaluationKey(const study::StudySpec& study, const std::string& model_key) {
  return model_key + " " + std::to_string(study.budget.response_iterations) + " " +
         std::to_string(study.budget.wall_s) + " " + std::to_string(study.threads);
}

}  // namespace

MpiCandidateDistributor::MpiCandidateDistributor(int ranks)
    : ranks_(ranks), evaluated_(static_cast<std::size_t>(ranks), 0) {}

MpiCandidateDistributor::~MpiCandidateDistributor() {
  stopWorkers();
}

void MpiCandidateDistributor::stopWorkers() {
  if (stopped_)
    return;
  stopped_ = true;
  for (int rank = 1; rank < ranks_; ++rank)
    send({}, rank, kStop);
}

std::uint64_t MpiCandidateDistributor::studyId(const study::StudySpec& study,
                                               const std::string& model_key) {
  const std::string key = evaluationKey(study, model_key);
  if (const auto it = study_ids_.find(key); it != study_ids_.end())
    return it->second;
  const std::uint64_t id = study_ids_.size() + 1;
  study_ids_.emplace(key, id);
  std::string message;
  appendValue(message, id);
  message += study::writeStudy(study);
  for (int rank = 1; rank < ranks_; ++rank)
    send(message, rank, kStudy);
  return id;
}

void MpiCandidateDistributor::prepare(const study::StudySpec& study, const std::string& model_key) {
  studyId(study, model_key);
}

std::vector<std::optional<study::DesignResult>> MpiCandidateDistributor::evaluate(
    const study::StudySpec& study, const std::string& model_key,
    std::span<const model::DesignVector> designs, const LocalEvaluation& local,
    std::stop_token stop) {
  const std::uint64_t id = studyId(study, model_key);
  const auto chunk = static_cast<std::size_t>(std::max(1, study.threads));
  std::vector<std::optional<study::DesignResult>> results(designs.size());
  CandidateQueue queue(designs.size(), stop);

  std::atomic<std::size_t> evaluated_here = 0;
  std::vector<std::jthread> threads;
  for (std::size_t t = 0; t < (evaluate_here_ ? chunk : 0); ++t) {
    threads.emplace_back([&] {
      for (auto slots = queue.take(1); !slots.empty(); slots = queue.take(1)) {
        results[slots[0]] = local(designs[slots[0]]);
        ++evaluated_here;
      }
    });
  }

  std::vector<bool> busy(static_cast<std::size_t>(ranks_), false);
  int outstanding = 0;
  std::string failure;
  Poller poller;
  for (;;) {
    for (int rank = 1; rank < ranks_ && failure.empty(); ++rank) {
      if (busy[static_cast<std::size_t>(rank)])
        continue;
      const std::vector<std::uint32_t> slots = queue.take(chunk);
      if (slots.empty())
        break;
      std::string message;
      appendValue(message, id);
      appendValue(message, static_cast<std::uint32_t>(slots.size()));
      for (const std::uint32_t slot : slots) {
        appendValue(message, slot);
        study::appendBytes(message, designs[slot]);
      }
      send(message, rank, kWork);
      busy[static_cast<std::size_t>(rank)] = true;
      ++outstanding;
      poller.restart();
    }
    if (outstanding == 0 && (queue.exhausted() || !failure.empty()))
      break;
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
    if (!flag) {
      poller.pause();
      continue;
    }
    poller.restart();
    const std::string bytes = receive(status);
    busy[static_cast<std::size_t>(status.MPI_SOURCE)] = false;
    --outstanding;
    std::string_view in = bytes;
    if (status.MPI_TAG == kFailure) {
      if (failure.empty())
        failure = "MPI rank " + std::to_string(status.MPI_SOURCE) + ": " + bytes;
      queue.abandon();
      continue;
    }
    if (status.MPI_TAG != kResults)
      throw std::runtime_error("an MPI message of unknown tag " + std::to_string(status.MPI_TAG) +
                               " from rank " + std::to_string(status.MPI_SOURCE));
    const auto count = readValue<std::uint32_t>(in);
    for (std::uint32_t k = 0; k < count; ++k) {
      const auto slot = readValue<std::uint32_t>(in);
      if (slot >= results.size())
        throw std::runtime_error("MPI rank " + std::to_string(status.MPI_SOURCE) +
                                 " answered for a candidate it was not sent");
      results[slot] = study::readDesignResult(in);
    }
    evaluated_[static_cast<std::size_t>(status.MPI_SOURCE)] += count;
  }
  threads.clear();  // joins this process's evaluations
  evaluated_[0] += evaluated_here;
  if (!failure.empty())
    throw std::runtime_error(failure);
  return results;
}

}  // namespace rotorstudio::distributed
