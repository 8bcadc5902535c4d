#include "mpi_jobs.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace rotorstudio::test {

namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> commandLine(std::optional<int> ranks,
                                     const std::vector<std::string>& args) {
  std::vector<std::string> argv;
  if (ranks) {
    argv = {ROTORSTUDIO_MPIEXEC, "-n", std::to_string(*ranks)};
  }
  argv.emplace_back(ROTORSTUDIO_CLI);
  argv.insert(argv.end(), args.begin(), args.end());
  return argv;
}

pid_t spawn(const std::vector<std::string>& command, const fs::path& out, const fs::path& err) {
  const pid_t child = ::fork();
  if (child != 0)
    return child;
  // Open MPI refuses to run as root (as CI does) and more ranks than cores without these; they
  // are the tests' environment, never the product's.
  ::setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
  ::setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
  ::setenv("OMPI_MCA_rmaps_base_oversubscribe", "1", 1);
  const int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const int in = ::open("/dev/null", O_RDONLY);
  ::dup2(o, 1);
  ::dup2(e, 2);
  ::dup2(in, 0);
  std::vector<char*> argv;
  for (const std::string& a : command)
    argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  ::execv(argv[0], argv.data());
  ::_exit(127);
}

JobResult finish(pid_t child, const fs::path& out, const fs::path& err) {
  int status = 0;
  ::waitpid(child, &status, 0);
  JobResult r;
  r.exit_code = WIFSIGNALED(status) ? -WTERMSIG(status) : WEXITSTATUS(status);
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

// The parent process id of `pid` (field 4 of /proc/PID/stat), or -1.
pid_t parentOf(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string text;
  std::getline(in, text);
  const std::size_t close = text.rfind(')');
  if (close == std::string::npos)
    return -1;
  std::istringstream rest(text.substr(close + 2));
  char state = 0;
  pid_t parent = -1;
  rest >> state >> parent;
  return parent;
}

}  // namespace

JobResult runJob(std::optional<int> ranks, const std::vector<std::string>& args,
                 const fs::path& dir) {
  const fs::path out = dir / "job.out", err = dir / "job.err";
  return finish(spawn(commandLine(ranks, args), out, err), out, err);
}

BackgroundJob::BackgroundJob(int ranks, const std::vector<std::string>& args, const fs::path& dir)
    : out_(dir / "background.out"), err_(dir / "background.err") {
  launcher_ = spawn(commandLine(ranks, args), out_, err_);
}

std::optional<pid_t> BackgroundJob::rankPid(int rank) const {
  const std::string wanted = "OMPI_COMM_WORLD_RANK=" + std::to_string(rank);
  for (const auto& entry : fs::directory_iterator("/proc")) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos)
      continue;
    const auto pid = static_cast<pid_t>(std::stol(name));
    if (parentOf(pid) != launcher_)
      continue;
    std::ifstream in(entry.path() / "environ");
    std::string variable;
    while (std::getline(in, variable, '\0')) {
      if (variable == wanted)
        return pid;
    }
  }
  return std::nullopt;
}

JobResult BackgroundJob::wait() {
  return finish(launcher_, out_, err_);
}

}  // namespace rotorstudio::test
