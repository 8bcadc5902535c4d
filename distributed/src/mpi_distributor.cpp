#include "rotorstudio/distributed/mpi_distributor.hpp"

#include <algorithm>
#include <stdexcept>
#include <string_view>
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

// One evaluate() call: its candidates, results and the chunks it has at the workers. The results
// of a chunk are stored by whichever thread receives them (under the distributor's lock).
struct MpiCandidateDistributor::Batch {
  Batch(std::uint64_t study_id, std::size_t chunk_size,
        std::span<const model::DesignVector> batch_designs, std::stop_token stop)
      : id(study_id),
        chunk(chunk_size),
        designs(batch_designs),
        results(batch_designs.size()),
        queue(batch_designs.size(), std::move(stop)) {}

  const std::uint64_t id;
  const std::size_t chunk;  // candidates per message to a worker
  const std::span<const model::DesignVector> designs;
  std::vector<std::optional<study::DesignResult>> results;
  CandidateQueue queue;
  int outstanding = 0;  // chunks at the workers
  std::string failure;  // the first worker's failure
};

MpiCandidateDistributor::MpiCandidateDistributor(int ranks)
    : ranks_(ranks),
      working_for_(static_cast<std::size_t>(ranks), nullptr),
      evaluated_(static_cast<std::size_t>(ranks), 0) {}

MpiCandidateDistributor::~MpiCandidateDistributor() {
  stopWorkers();
}

void MpiCandidateDistributor::stopWorkers() {
  const std::lock_guard lock(mpi_);
  if (stopped_)
    return;
  stopped_ = true;
  for (int rank = 1; rank < ranks_; ++rank)
    send({}, rank, kStop);
}

std::vector<std::size_t> MpiCandidateDistributor::evaluatedByRank() const {
  const std::lock_guard lock(mpi_);
  return evaluated_;
}

std::uint64_t MpiCandidateDistributor::studyId(const study::StudySpec& study,
                                               const std::string& model_key) {
  const std::string key = evaluationKey(study, model_key);
  if (const auto it = study_ids_.find(key); it != study_ids_.end())
    return it->second;
  const std::uint64_t id = study_ids_.size() + 1;
  study_ids_.emplace(key, id);
  local_slots_.widen(study.threads);
  std::string message;
  appendValue(message, id);
  message += study::writeStudy(study);
  for (int rank = 1; rank < ranks_; ++rank)
    send(message, rank, kStudy);
  return id;
}

void MpiCandidateDistributor::prepare(const study::StudySpec& study, const std::string& model_key) {
  const std::lock_guard lock(mpi_);
  studyId(study, model_key);
}

bool MpiCandidateDistributor::exchange(Batch& batch) {
  const std::lock_guard lock(mpi_);
  for (int rank = 1; rank < ranks_ && batch.failure.empty(); ++rank) {
    Batch*& owner = working_for_[static_cast<std::size_t>(rank)];
    if (owner)
      continue;
    const std::vector<std::uint32_t> slots = batch.queue.take(batch.chunk);
    if (slots.empty())
      break;
    std::string message;
    appendValue(message, batch.id);
    appendValue(message, static_cast<std::uint32_t>(slots.size()));
    for (const std::uint32_t slot : slots) {
      appendValue(message, slot);
      study::appendBytes(message, batch.designs[slot]);
    }
    send(message, rank, kWork);
    owner = &batch;
    ++batch.outstanding;
  }
  int flag = 0;
  MPI_Status status;
  MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
  if (!flag)
    return false;
  const std::string bytes = receive(status);
  const std::string rank = std::to_string(status.MPI_SOURCE);
  Batch* const owner = working_for_[static_cast<std::size_t>(status.MPI_SOURCE)];
  if (!owner)
    throw std::runtime_error("MPI rank " + rank + " answered without having been sent work");
  working_for_[static_cast<std::size_t>(status.MPI_SOURCE)] = nullptr;
  --owner->outstanding;
  if (status.MPI_TAG != kResults) {
    if (owner->failure.empty()) {
      owner->failure = status.MPI_TAG == kFailure
                           ? "MPI rank " + rank + ": " + bytes
                           : "an MPI message of unknown tag " + std::to_string(status.MPI_TAG) +
                                 " from rank " + rank;
    }
    owner->queue.abandon();
    return true;
  }
  std::string_view in = bytes;
  const auto count = readValue<std::uint32_t>(in);
  for (std::uint32_t k = 0; k < count; ++k) {
    const auto slot = readValue<std::uint32_t>(in);
    if (slot >= owner->results.size()) {
      owner->failure = "MPI rank " + rank + " answered for a candidate it was not sent";
      owner->queue.abandon();
      return true;
    }
    owner->results[slot] = study::readDesignResult(in);
  }
  evaluated_[static_cast<std::size_t>(status.MPI_SOURCE)] += count;
  return true;
}

std::vector<std::optional<study::DesignResult>> MpiCandidateDistributor::evaluate(
    const study::StudySpec& study, const std::string& model_key,
    std::span<const model::DesignVector> designs, const LocalEvaluation& local,
    std::stop_token stop) {
  std::uint64_t id = 0;
  {
    const std::lock_guard lock(mpi_);
    id = studyId(study, model_key);
  }
  const auto chunk = static_cast<std::size_t>(std::max(1, study.threads));
  Batch batch(id, chunk, designs, std::move(stop));

  study::SlotEvaluations here(
      local_slots_, evaluate_here_ ? static_cast<int>(chunk) : 0,
      [&]() -> std::optional<std::size_t> {
        const std::vector<std::uint32_t> slots = batch.queue.take(1);
        return slots.empty() ? std::nullopt : std::optional<std::size_t>(slots[0]);
      },
      [&] { return batch.queue.exhausted(); },
      [&](std::size_t k) { batch.results[k] = local(designs[k]); });

  Poller poller;
  for (;;) {
    if (exchange(batch)) {
      poller.restart();
      continue;
    }
    {
      const std::lock_guard lock(mpi_);
      if (batch.outstanding == 0 && (batch.queue.exhausted() || !batch.failure.empty()))
        break;
    }
    poller.pause();
  }
  const std::size_t evaluated_here = here.finish();
  {
    const std::lock_guard lock(mpi_);
    evaluated_[0] += evaluated_here;
  }
  if (!batch.failure.empty())
    throw std::runtime_error(batch.failure);
  return std::move(batch.results);
}

}  // namespace rotorstudio::distributed
