#pragma once
// rotorstudio-cli as a child process that a test can watch and kill: started in the background
// with its stdout in a file and its stderr discarded (ROTORSTUDIO_CLI, the binary of this tree).
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

namespace rotorstudio::test {

inline pid_t startCli(const std::vector<std::string>& args, const std::filesystem::path& out) {
  const pid_t child = ::fork();
  if (child == 0) {
    const int fd = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 1);
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 2);
    std::vector<char*> argv = {const_cast<char*>(ROTORSTUDIO_CLI)};
    for (const auto& a : args)
      argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(ROTORSTUDIO_CLI, argv.data());
    ::_exit(127);
  }
  return child;
}

// Waits for `child`: its exit code, or minus the signal that ended it.
inline int finishCli(pid_t child) {
  int status = 0;
  ::waitpid(child, &status, 0);
  if (WIFSIGNALED(status))
    return -WTERMSIG(status);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace rotorstudio::test
