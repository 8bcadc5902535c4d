#pragma once
// RunOwner: the process that writes a run, stored in the run's row while it runs, so that a run
// whose process is gone (killed, crashed, the machine rebooted) is told from one still going.
// It names the host, the process id and the process's start time (clock ticks after boot, from
// /proc/PID/stat): a process id the system gave again to another process is not taken for the
// writer. Only a process on the same host can tell: another host's run is Unknown (shown as
// running), as is an owner that cannot be read.
#include <optional>
#include <string>

namespace rotorstudio::database {

struct RunOwner {
  std::string host;
  long long pid = 0;
  long long start_ticks = 0;

  // This process.
  static RunOwner self();
  // "host pid start_ticks", what the runs table stores; parse() reads it back (nullopt for any
  // other text).
  std::string text() const;
  static std::optional<RunOwner> parse(const std::string& text);
};

enum class Liveness { Alive, Gone, Unknown };

// Whether `owner` still runs: Alive or Gone on this host, Unknown on another one.
Liveness liveness(const RunOwner& owner);

// The liveness of a run whose row says status "running" and owner `owner_text`: a row with no
// owner was written by a version that did not record one, and no process of it can still be
// writing after this version opened the file: Gone.
Liveness runningRunLiveness(const std::string& owner_text);

}  // namespace rotorstudio::database
