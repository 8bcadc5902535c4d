#include "rotorstudio/distributed/mpi_worker.hpp"

#include <cstdint>
#include <exception>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "messages.hpp"
#include "rotorstudio/numerics/thread_pool.hpp"
#include "rotorstudio/study/design_result_bytes.hpp"
#include "rotorstudio/study/study_file.hpp"
#include "rotorstudio/study/study_runner.hpp"

namespace rotorstudio::distributed {

namespace {

// A study rank 0 sent: its runner (with its baseline evaluated) or why there is none.
struct WorkerStudy {
  std::unique_ptr<study::StudyRunner> runner;
  std::unique_ptr<numerics::ThreadPool> pool;
  std::string failure;
};

WorkerStudy prepareStudy(const std::string& text) {
  WorkerStudy s;
  try {
    const study::StudySpec spec = study::parseStudy(
        text, "the study sent by rank 0", [](const std::string&) -> study::RotorText {
          throw std::runtime_error("the study sent by rank 0 has no inline rotor");
        });
    s.runner = std::make_unique<study::StudyRunner>(spec);
    s.runner->baseline();
    s.pool = std::make_unique<numerics::ThreadPool>(static_cast<std::size_t>(spec.threads));
  } catch (const std::exception& e) {
    s.runner.reset();
    s.failure = e.what();
  }
  return s;
}

// The answer to one kWork message: its designs evaluated, or the failure to send instead.
void answerWork(std::string_view in, std::map<std::uint64_t, WorkerStudy>& studies) {
  const auto id = readValue<std::uint64_t>(in);
  const auto count = readValue<std::uint32_t>(in);
  std::vector<std::uint32_t> slots(count);
  std::vector<model::DesignVector> designs(count);
  for (std::uint32_t k = 0; k < count; ++k) {
    slots[k] = readValue<std::uint32_t>(in);
    designs[k] = study::readDesignVector(in);
  }
  const auto it = studies.find(id);
  if (it == studies.end() || !it->second.runner) {
    send(it == studies.end() ? "candidates of a study it was not sent" : it->second.failure, 0,
         kFailure);
    return;
  }
  WorkerStudy& s = it->second;
  std::vector<study::DesignResult> results(count);
  s.pool->parallelFor(0, count, [&](std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end; ++k)
      results[k] = s.runner->evaluate(designs[k]);
  });
  std::string out;
  appendValue<std::uint32_t>(out, count);
  for (std::uint32_t k = 0; k < count; ++k) {
    appendValue<std::uint32_t>(out, slots[k]);
    study::appendBytes(out, results[k]);
  }
  send(out, 0, kResults);
}

}  // namespace

void serveCandidates() {
  std::map<std::uint64_t, WorkerStudy> studies;
  for (;;) {
    const MPI_Status status = waitForMessage(0);
    const std::string bytes = receive(status);
    std::string_view in = bytes;
    switch (status.MPI_TAG) {
      case kStop:
        return;
      case kStudy: {
        const auto id = readValue<std::uint64_t>(in);
        studies[id] = prepareStudy(std::string(in));
        break;
      }
      case kWork:
        answerWork(in, studies);
        break;
      default:
        throw std::runtime_error("an MPI message of unknown tag " + std::to_string(status.MPI_TAG) +
                                 " from rank 0");
    }
  }
}

}  // namespace rotorstudio::distributed
