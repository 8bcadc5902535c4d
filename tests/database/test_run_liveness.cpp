// A run whose process is gone is not "running": a process that began a run and
// was killed (SIGKILL, no chance to write anything) leaves a run that the next opening of the
// session marks "interrupted", read-write (stored) or read-only (as read); a run whose process
// is alive stays "running".
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "rotorstudio/database/session.hpp"
#include "session_files.hpp"

namespace fs = std::filesystem;
using namespace rotorstudio;
using database::Session;

namespace {

fs::path freshPath(const std::string& name) {
  return test::freshSessionPath("rotorstudio-liveness-tests", name);
}

study::StudySpec smallStudy() {
  return test::presetStudy("liveness test");
}

// Runs `work` in a child process, which is then killed with SIGKILL (no chance to close or
// write anything more).
void runInAChildThatIsKilled(const std::function<void()>& work) {
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    work();
    ::raise(SIGKILL);
    ::_exit(3);  // not reached
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
}

// A child process begins a run in the session at `path`, closes it, and is killed.
void beginRunAndGetKilled(const fs::path& path) {
  runInAChildThatIsKilled([&path] {
    auto s = Session::open(path);
    s.beginRun(smallStudy(), "key");
  });
}

// A child process creates the session at `path`, begins a run and is killed while its
// connection is open (raise inside the scope): the committed pages are still in the -wal file,
// which a later opening must recover (a "hot" WAL).
void createBeginRunAndGetKilledWhileOpen(const fs::path& path) {
  runInAChildThatIsKilled([&path] {
    auto s = Session::create(path, smallStudy());
    s.beginRun(smallStudy(), "key");
    ::raise(SIGKILL);
  });
}

std::string storedStatus(Session& s, long long run) {
  return s.connection().queryText("SELECT status FROM runs WHERE id = " + std::to_string(run));
}

}  // namespace

TEST(RunLiveness, AKilledProcessesRunIsInterruptedWhenTheSessionIsOpened) {
  const auto path = freshPath("killed.rotorstudy");
  { Session::create(path, smallStudy()); }
  beginRunAndGetKilled(path);
  {
    auto read_only = Session::open(path, true);
    ASSERT_EQ(read_only.runs().size(), 1u);
    EXPECT_EQ(read_only.runs()[0].status, "interrupted");
    EXPECT_EQ(storedStatus(read_only, 1), "running");  // a read-only opening writes nothing
  }
  auto opened = Session::open(path);
  EXPECT_EQ(storedStatus(opened, 1), "interrupted");
  EXPECT_EQ(opened.run(1).status, "interrupted");
}

TEST(RunLiveness, ARunOfALiveProcessStaysRunning) {
  const auto path = freshPath("alive.rotorstudy");
  auto writer = Session::create(path, smallStudy());
  const long long run = writer.beginRun(smallStudy(), "key");
  auto other = Session::open(path);
  EXPECT_EQ(other.run(run).status, "running");
  EXPECT_EQ(storedStatus(other, run), "running");
}

// A writer killed with its connection open leaves a hot WAL whose index is gone: a read-only
// opening rebuilds the index and sees the run.
TEST(RunLiveness, AReadOnlyOpeningRecoversTheWalAKilledWriterLeft) {
  const auto path = freshPath("hot-wal.rotorstudy");
  createBeginRunAndGetKilledWhileOpen(path);
  ASSERT_TRUE(fs::exists(path.string() + "-wal"));
  fs::remove(path.string() + "-shm");
  auto read_only = Session::open(path, true);
  EXPECT_EQ(read_only.connection().queryText("PRAGMA integrity_check"), "ok");
  ASSERT_EQ(read_only.runs().size(), 1u);
  EXPECT_EQ(read_only.runs()[0].status, "interrupted");
}

// A process killed while it creates a session leaves no file at the session's path (the file
// is written beside it and renamed into place whole), and the next creation removes what it
// left there.
TEST(RunLiveness, AKilledCreationLeavesNoSessionAndItsRemainsAreRemoved) {
  const auto path = freshPath("killed-creation.rotorstudy");
  const fs::path partial = path.string() + ".999999999.partial";  // no process has this id
  for (const char* suffix : {"", "-wal", "-shm", "-journal"})
    std::ofstream(partial.string() + suffix) << "left by a killed process";
  const fs::path other = path.string() + ".notes.partial";  // not of the form <pid>.partial
  std::ofstream(other) << "a user's file";
  EXPECT_THROW(Session::open(path), database::DatabaseError);  // no session yet
  { Session::create(path, smallStudy()); }
  for (const char* suffix : {"", "-wal", "-shm", "-journal"})
    EXPECT_FALSE(fs::exists(partial.string() + suffix)) << suffix;
  EXPECT_TRUE(fs::exists(other));
  // The creation's own file is gone too: only the user's is left beside this session (the
  // folder is shared with the other tests, which may be creating sessions at the same time).
  int partials = 0;
  const std::string name = path.filename().string();
  for (const auto& entry : fs::directory_iterator(path.parent_path())) {
    const std::string file = entry.path().filename().string();
    partials += file.rfind(name, 0) == 0 && file.find(".partial") != std::string::npos;
  }
  EXPECT_EQ(partials, 1);
  EXPECT_EQ(Session::open(path).study().name, "liveness test");
}
