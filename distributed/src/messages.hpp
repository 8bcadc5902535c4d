#pragma once
// The messages between rank 0 (the optimizer, mpi_distributor.cpp) and the worker ranks
// (mpi_worker.cpp), on MPI_COMM_WORLD, each one MPI_BYTE message whose tag says what it holds:
//   kStudy   0 -> w   u64 study id, then the study file's text (study::writeStudy)
//   kWork    0 -> w   u64 study id, u32 count, then per design: u32 slot, the design's bytes
//   kResults w -> 0   u32 count, then per design: u32 slot, the result's bytes
//   kFailure w -> 0   the text of what the worker could not do (its study refused, ...)
//   kStop    0 -> w   nothing: the job ends
// A worker answers every kWork with one kResults or kFailure, and sends nothing else, so rank 0
// can send with blocking calls: a worker it sends to is never blocked sending to it.
#include <mpi.h>

#include <chrono>
#include <cstdint>
#include <string>
#include <string_view>
#include <thread>

#include "rotorstudio/study/design_result_bytes.hpp"

namespace rotorstudio::distributed {

using study::appendValue;
using study::readValue;

enum Tag : int { kStudy = 1, kWork = 2, kResults = 3, kFailure = 4, kStop = 5 };

// How a rank waits for a message: polling at once for the first kSpin after it began waiting
// (an answer usually follows at once: a worker's next chunk, rank 0's next result in a busy
// batch), then sleeping kPollInterval between polls, short against a candidate (0.05-2 s) and
// long enough that waiting does not take a core from the evaluations (MPI_Probe would spin).
inline constexpr std::chrono::microseconds kSpin{200};
inline constexpr std::chrono::microseconds kPollInterval{200};

class Poller {
 public:
  // Waiting begins (again).
  void restart() { since_ = std::chrono::steady_clock::now(); }
  // Between two polls.
  void pause() const {
    if (std::chrono::steady_clock::now() - since_ < kSpin)
      std::this_thread::yield();
    else
      std::this_thread::sleep_for(kPollInterval);
  }

 private:
  std::chrono::steady_clock::time_point since_ = std::chrono::steady_clock::now();
};

inline void send(const std::string& bytes, int rank, Tag tag) {
  MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, rank, tag, MPI_COMM_WORLD);
}

// Receives the message `status` announced (MPI_Probe or MPI_Iprobe).
inline std::string receive(const MPI_Status& status) {
  int size = 0;
  MPI_Get_count(&status, MPI_BYTE, &size);
  std::string bytes(static_cast<std::size_t>(size), '\0');
  MPI_Recv(bytes.data(), size, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
           MPI_STATUS_IGNORE);
  return bytes;
}

// Waits for the next message from `source` without spinning (MPI_Probe would take a core).
inline MPI_Status waitForMessage(int source) {
  Poller poller;
  for (;;) {
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(source, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
    if (flag)
      return status;
    poller.pause();
  }
}

}  // namespace rotorstudio::distributed
