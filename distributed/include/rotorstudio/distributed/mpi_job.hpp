#pragma once
// MpiJob: this process's place in an MPI job (Open MPI), or none. A process started by mpirun or
// srun (the launcher's environment says so: OMPI_COMM_WORLD_SIZE, PMIX_RANK or PMI_RANK) joins
// the job (MPI_Init_thread, MPI_THREAD_SERIALIZED: any thread may call MPI, one at a time, as
// the distributor's lock ensures); any other process does not touch MPI. The destructor leaves the
// job (MPI_Finalize).
namespace rotorstudio::distributed {

class MpiJob {
 public:
  MpiJob(int& argc, char**& argv);
  ~MpiJob();
  MpiJob(const MpiJob&) = delete;
  MpiJob& operator=(const MpiJob&) = delete;

  // Whether the launcher's environment names an MPI job.
  static bool launchedByMpi();

  bool joined() const { return joined_; }
  int rank() const { return rank_; }  // 0 outside a job
  int size() const { return size_; }  // 1 outside a job

 private:
  bool joined_ = false;
  int rank_ = 0;
  int size_ = 1;
};

}  // namespace rotorstudio::distributed
