// The `.rotorstudy` file alone is the whole session: a finished run is in the
// main file, not only in its `-wal` file, while the session stays open and after every
// connection closed (a read-only one last, as the GUI's); a Save As copy is whole by itself; a
// file refused on opening keeps no `-wal`/`-shm` files beside it.
#include <gtest/gtest.h>

#include <filesystem>
#include <limits>
#include <string>

#include "rotorstudio/database/connection.hpp"
#include "rotorstudio/database/session.hpp"
#include "session_files.hpp"

namespace fs = std::filesystem;
using namespace rotorstudio;
using database::DatabaseError;
using database::Session;

namespace {

fs::path freshPath(const std::string& name) {
  return test::freshSessionPath("rotorstudio-whole-file-tests", name);
}

study::StudySpec smallStudy() {
  return test::presetStudy("whole file test");
}

study::StudyProgress generation(int g) {
  study::StudyProgress p;
  p.generation = g;
  p.best_objective = 0.9;
  p.mean_objective = 1.0;
  p.worst_objective = std::numeric_limits<double>::infinity();
  p.best.design = {0.0108, 0.0268, 0.00615, 1.0};
  p.report.best_genome = {0.0108, 0.0268, 0.00615, 1.0};
  p.report.population = {{0.0108, 0.0268, 0.00615, 1.0}};
  p.report.fitness = {0.9};
  return p;
}

study::StudyResult completed() {
  study::StudyResult r;
  r.ga.status = optim::GaStatus::Completed;
  r.best.design = {0.0108, 0.0268, 0.00615, 1.0};
  r.best_objective = 0.9;
  r.baseline_objective = 1.0;
  return r;
}

// Writes one run of two generations, finished, through `writer`.
long long writeFinishedRun(Session& writer) {
  const long long run = writer.beginRun(smallStudy(), "key");
  writer.recordGeneration(run, generation(0));
  writer.recordGeneration(run, generation(1));
  writer.finishRun(run, completed());
  return run;
}

// What a copy of the main file alone (no -wal, no -shm) holds: the status of its only run.
std::string statusInMainFileAlone(const fs::path& path) {
  const auto copy = freshPath("alone-" + path.filename().string());
  fs::copy_file(path, copy);
  auto s = Session::open(copy, true);
  const auto runs = s.runs();
  if (runs.size() != 1)
    return "runs: " + std::to_string(runs.size());
  return runs[0].status + " " + std::to_string(runs[0].last_generation);
}

}  // namespace

TEST(SessionFileWhole, AFinishedRunIsInTheMainFileWhileTheSessionIsOpen) {
  const auto path = freshPath("open.rotorstudy");
  auto writer = Session::create(path, smallStudy());
  auto reader = Session::open(path, true);  // the GUI's connection
  writeFinishedRun(writer);
  EXPECT_EQ(reader.runs().size(), 1u);
  EXPECT_EQ(statusInMainFileAlone(path), "completed 1");
}

TEST(SessionFileWhole, TheMainFileIsWholeWhenAReadOnlyConnectionClosesLast) {
  const auto path = freshPath("closed.rotorstudy");
  {
    auto reader = std::make_unique<Session>(Session::create(path, smallStudy()));
    reader.reset();
    reader = std::make_unique<Session>(Session::open(path, true));
    {
      auto writer = Session::open(path);
      const long long run = writer.beginRun(smallStudy(), "key");
      writer.recordGeneration(run, generation(0));
    }  // the writer closes with the run unfinished (stopped by a quit)
    EXPECT_EQ(reader->runs().size(), 1u);
  }
  EXPECT_EQ(statusInMainFileAlone(path), "running 0");
  if (fs::exists(path.string() + "-wal")) {
    EXPECT_EQ(fs::file_size(path.string() + "-wal"), 0u) << "data left in the -wal file";
  }
}

TEST(SessionFileWhole, ASaveAsCopyIsWholeByItself) {
  const auto path = freshPath("source.rotorstudy");
  const auto target = freshPath("saved-as.rotorstudy");
  auto writer = Session::create(path, smallStudy());
  writeFinishedRun(writer);
  auto reader = Session::open(path, true);
  reader.backupTo(target);
  EXPECT_FALSE(fs::exists(target.string() + "-wal"));
  EXPECT_FALSE(fs::exists(target.string() + "-shm"));
  EXPECT_EQ(statusInMainFileAlone(target), "completed 1");
}

// The main file of a session copied without its -wal (a WAL-mode database with no tables) and
// another application's WAL-mode database: refused, and no -wal or -shm file is left beside them.
TEST(SessionFileWhole, ARefusedFileKeepsNoWalOrShmFiles) {
  const auto empty_wal = freshPath("empty-wal.rotorstudy");
  { database::Connection db(empty_wal, database::Connection::Mode::Create); }
  const auto foreign = freshPath("foreign-wal.rotorstudy");
  {
    database::Connection db(foreign, database::Connection::Mode::Create);
    db.execute("CREATE TABLE notes(text TEXT); INSERT INTO notes VALUES ('hello')");
  }
  for (const fs::path& file : {empty_wal, foreign}) {
    ASSERT_FALSE(fs::exists(file.string() + "-wal")) << file;
    for (const bool read_only : {true, false}) {
      EXPECT_THROW(Session::open(file, read_only), DatabaseError) << file;
      EXPECT_FALSE(fs::exists(file.string() + "-wal")) << file << " read-only " << read_only;
      EXPECT_FALSE(fs::exists(file.string() + "-shm")) << file << " read-only " << read_only;
    }
  }
}
