#pragma once
// The command line's place in an MPI job (`mpirun -n N rotorstudio-cli optimize ...`, docs/
// cluster.md): rank 0 runs the command, the only writer of its session, and spreads its studies'
// candidates over the other ranks, which serve them until the command ends. Outside a job, or in
// a job of one rank, the command runs as in any process. A build without MPI (ROTORSTUDIO_MPI
// OFF) refuses to run as one of several ranks, which would each run the whole command.
#include <memory>

#include "rotorstudio/study/candidate_distributor.hpp"

namespace rotorstudio::cli {

class Distribution {
 public:
  // Joins the MPI job the launcher's environment names, if any (std::runtime_error if it
  // cannot).
  Distribution(int& argc, char**& argv);
  ~Distribution();  // ends the workers' service and leaves the job
  Distribution(const Distribution&) = delete;
  Distribution& operator=(const Distribution&) = delete;

  // Whether this process is a worker rank (not rank 0 of a job of several ranks).
  bool isWorker() const;
  // A worker's whole life: serves rank 0's candidates until it ends the job; the exit code.
  int serve();

 private:
  struct Job;
  std::unique_ptr<Job> job_;
};

// The distributor of this process's studies (rank 0 of a job of several ranks), or null: what
// the commands hand to their StudyRunners and StudyServices.
std::shared_ptr<study::CandidateDistributor> candidateDistributor();

}  // namespace rotorstudio::cli
