#include "rotorstudio/distributed/mpi_job.hpp"

#include <mpi.h>

#include <cstdlib>
#include <stdexcept>

namespace rotorstudio::distributed {

bool MpiJob::launchedByMpi() {
  for (const char* variable : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK"}) {
    if (std::getenv(variable))
      return true;
  }
  return false;
}

MpiJob::MpiJob(int& argc, char**& argv) {
  if (!launchedByMpi())
    return;
  int provided = 0;
  if (MPI_Init_thread(&argc, &argv, MPI_THREAD_SERIALIZED, &provided) != MPI_SUCCESS)
    throw std::runtime_error("MPI_Init_thread failed");
  if (provided < MPI_THREAD_SERIALIZED) {
    MPI_Finalize();
    throw std::runtime_error(
        "the MPI library does not allow calls from several threads (MPI_THREAD_SERIALIZED)");
  }
  joined_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiJob::~MpiJob() {
  if (joined_)
    MPI_Finalize();
}

}  // namespace rotorstudio::distributed
