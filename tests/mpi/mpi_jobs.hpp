#pragma once
// Test helpers for rotorstudio-cli under mpirun: a job run to its end, or started and watched so
// that one of its ranks can be killed.
#include <sys/types.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace rotorstudio::test {

struct JobResult {
  int exit_code = -1;  // the launcher's (mpirun's) exit code; -signal if it was killed
  std::string out, err;
};

// `rotorstudio-cli args...`, under `mpirun -n ranks` when ranks is given, to its end.
JobResult runJob(std::optional<int> ranks, const std::vector<std::string>& args,
                 const std::filesystem::path& dir);

// A job started in the background (mpirun -n ranks rotorstudio-cli args...).
class BackgroundJob {
 public:
  BackgroundJob(int ranks, const std::vector<std::string>& args, const std::filesystem::path& dir);
  // The process id of rank `rank` (a child of mpirun), once it has started.
  std::optional<pid_t> rankPid(int rank) const;
  JobResult wait();

 private:
  pid_t launcher_ = -1;
  std::filesystem::path out_, err_;
};

}  // namespace rotorstudio::test
