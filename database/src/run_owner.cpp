#include "rotorstudio/database/run_owner.hpp"

#include <unistd.h>

#include <fstream>
#include <sstream>

namespace rotorstudio::database {

namespace {

std::string hostName() {
  char name[256] = {};
  if (::gethostname(name, sizeof name - 1) != 0)
    return "unknown-host";
  return name;
}

// Field 22 of /proc/PID/stat (the start time in clock ticks after boot); nullopt when there is
// no such process or it has ended (a zombie: state Z). The second field, the command name in
// parentheses, may hold spaces.
std::optional<long long> startTicks(long long pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!in || !std::getline(in, line))
    return std::nullopt;
  const auto close = line.rfind(')');
  if (close == std::string::npos)
    return std::nullopt;
  std::istringstream fields(line.substr(close + 1));
  std::string field;
  fields >> field;  // field 3, the state
  if (field == "Z" || field == "X")
    return std::nullopt;
  for (int i = 4; i < 22; ++i)  // fields 4 to 21
    fields >> field;
  long long ticks = 0;
  if (!(fields >> ticks))
    return std::nullopt;
  return ticks;
}

}  // namespace

RunOwner RunOwner::self() {
  RunOwner o;
  o.host = hostName();
  o.pid = static_cast<long long>(::getpid());
  o.start_ticks = startTicks(o.pid).value_or(0);
  return o;
}

std::string RunOwner::text() const {
  return host + " " + std::to_string(pid) + " " + std::to_string(start_ticks);
}

std::optional<RunOwner> RunOwner::parse(const std::string& text) {
  std::istringstream in(text);
  RunOwner o;
  if (!(in >> o.host >> o.pid >> o.start_ticks) || o.pid <= 0)
    return std::nullopt;
  std::string rest;
  if (in >> rest)
    return std::nullopt;
  return o;
}

Liveness liveness(const RunOwner& owner) {
  if (owner.host != hostName())
    return Liveness::Unknown;
  const std::optional<long long> ticks = startTicks(owner.pid);
  return ticks && *ticks == owner.start_ticks ? Liveness::Alive : Liveness::Gone;
}

Liveness runningRunLiveness(const std::string& owner_text) {
  if (owner_text.empty())
    return Liveness::Gone;
  const std::optional<RunOwner> owner = RunOwner::parse(owner_text);
  return owner ? liveness(*owner) : Liveness::Unknown;
}

}  // namespace rotorstudio::database
