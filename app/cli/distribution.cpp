#include "distribution.hpp"

#include <cstdlib>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#if ROTORSTUDIO_HAS_MPI
#include <mpi.h>

#include "rotorstudio/distributed/mpi_distributor.hpp"
#include "rotorstudio/distributed/mpi_job.hpp"
#include "rotorstudio/distributed/mpi_worker.hpp"
#endif

namespace rotorstudio::cli {

namespace {

std::shared_ptr<study::CandidateDistributor>& processDistributor() {
  static std::shared_ptr<study::CandidateDistributor> distributor;
  return distributor;
}

}  // namespace

std::shared_ptr<study::CandidateDistributor> candidateDistributor() {
  return processDistributor();
}

#if ROTORSTUDIO_HAS_MPI

struct Distribution::Job {
  Job(int& argc, char**& argv) : mpi(argc, argv) {}
  distributed::MpiJob mpi;
  std::shared_ptr<distributed::MpiCandidateDistributor> distributor;
};

Distribution::Distribution(int& argc, char**& argv) : job_(std::make_unique<Job>(argc, argv)) {
  if (job_->mpi.rank() == 0 && job_->mpi.size() > 1) {
    job_->distributor = std::make_shared<distributed::MpiCandidateDistributor>(job_->mpi.size());
    processDistributor() = job_->distributor;
  }
}

Distribution::~Distribution() {
  processDistributor().reset();
  if (!job_->distributor)
    return;
  job_->distributor->stopWorkers();
  const std::vector<std::size_t>& counts = job_->distributor->evaluatedByRank();
  std::size_t total = 0;
  for (const std::size_t n : counts)
    total += n;
  if (total == 0)
    return;
  std::cerr << "MPI: " << counts.size() << " ranks; candidates evaluated by rank:";
  for (std::size_t rank = 0; rank < counts.size(); ++rank)
    std::cerr << ' ' << rank << ':' << counts[rank];
  std::cerr << '\n';
}

bool Distribution::isWorker() const {
  return job_->mpi.rank() > 0;
}

int Distribution::serve() {
  try {
    distributed::serveCandidates();
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "rotorstudio-cli (MPI rank " << job_->mpi.rank() << "): " << e.what() << '\n';
    MPI_Abort(MPI_COMM_WORLD, 1);
    return 1;
  }
}

#else

struct Distribution::Job {};

Distribution::Distribution(int&, char**&) {
  const char* size = std::getenv("OMPI_COMM_WORLD_SIZE");
  if (size && std::string(size) != "1")
    throw std::runtime_error(
        "this rotorstudio-cli was built without MPI (ROTORSTUDIO_MPI=OFF): started as one of " +
        std::string(size) + " ranks, each would run the whole command");
}

Distribution::~Distribution() = default;

bool Distribution::isWorker() const {
  return false;
}

int Distribution::serve() {
  return 0;
}

#endif

}  // namespace rotorstudio::cli
