// Study session databases: the round trip of every stored quantity, refusal of files that are
// not usable sessions (docs/validation.md item 22) without touching them, read-only opening, the
// migration of a version-1 fixture, and a reader reading while a writer writes.
#include <gtest/gtest.h>

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <thread>

#include "rotorstudio/database/session.hpp"
#include "rotorstudio/database/session_schema.hpp"
#include "rotorstudio/database/statement.hpp"
#include "rotorstudio/model/rotor_file.hpp"
#include "rotorstudio/study/study_file.hpp"
#include "rotorstudio/study/study_spec.hpp"
#include "session_files.hpp"

namespace fs = std::filesystem;
using namespace rotorstudio;
using database::DatabaseError;
using database::Session;

namespace {

fs::path tempPath(const std::string& name) {
  return test::freshSessionPath("rotorstudio-session-tests", name);
}

std::string bytesOf(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

study::StudySpec smallStudy() {
  study::StudySpec s = test::presetStudy("session test");
  s.ga.generations = 5;
  s.ga.seed = 99;
  return s;
}

study::DesignResult result(double scale, bool converged) {
  study::DesignResult r;
  r.design = {0.0108 * scale, 0.0268, 0.00615 / scale, 1.0 + 1e-17 * scale};
  r.converged = converged;
  r.failure = converged ? "" : "the trim did not converge in 40 iterations";
  r.normalized = {0.1 * scale, 0.2, 0.3, 0.4, 0.5, std::nextafter(0.6, 1.0)};
  r.steady = {1e-3, -2e-3, 0.07 * scale, 4e-4, 5e-5, -6e-3};
  r.trim.controls = {0.25, 0.01, -0.08, 0.09, -0.04};
  r.trim.tail_thrust = 1e-3;
  r.trim.ct = 0.0049;
  r.trim.residual = {1e-10, -2e-10, 3e-11, 0, 0, 5e-12};
  r.trim_iterations = 5;
  r.response_solves = 10;
  r.wall_ms = 480.25;
  return r;
}

study::StudyProgress progress(int generation) {
  study::StudyProgress p;
  p.generation = generation;
  p.best_objective = 0.9 - 0.01 * generation;
  p.mean_objective = 1.1;
  p.worst_objective = std::numeric_limits<double>::infinity();
  p.failed = 1;
  p.evaluations = static_cast<std::size_t>(3 + 6 * generation);
  p.computed = p.evaluations - 1;
  p.wall_s = 1.5 * generation;
  p.best = result(1.0 + 0.01 * generation, true);
  p.report.generation = generation;
  p.report.best_genome = {0.011, 0.025, 0.006, 1.05};
  p.report.generations_without_improvement = generation % 2;
  p.report.population = {
      {0.011, 0.025, 0.006, 1.05}, {0.012, 0.026, 0.007, 1.1}, {0.01, 0.027, 0.005, 0.9}};
  p.report.fitness = {p.best_objective, 1.0, std::numeric_limits<double>::infinity()};
  p.batch = {result(1.0 + 0.01 * generation, true), result(2.0 + generation, false)};
  return p;
}

// A session with one run of two generations and a stored response.
fs::path writtenSession(const std::string& name) {
  const auto path = tempPath(name);
  auto s = Session::create(path, smallStudy());
  const long long run = s.beginRun(smallStudy(), "0123456789abcdef");
  s.recordGeneration(run, progress(0));
  s.recordGeneration(run, progress(1));
  aeroelastic::Evaluation e;
  e.psi = {0.0, 1.0, 2.0};
  e.tip_flap = {0.01, 0.02, 0.03};
  e.tip_lag = {-0.01, -0.02, -0.03};
  e.tip_torsion = {0.001, 0.002, 0.003};
  e.hub_loads = {{1, 2, 3, 4, 5, 6}, {7, 8, 9, 10, 11, 12}, {13, 14, 15, 16, 17, 18}};
  s.storeResponse(run, "baseline", "0123456789abcdef", {0.0108, 0.0268, 0.00615, 1.0}, e);
  return path;
}

void expectRefused(const fs::path& path, const std::string& problem) {
  const std::string before = bytesOf(path);
  try {
    Session::open(path);
    ADD_FAILURE() << path << " was accepted";
  } catch (const DatabaseError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(path.string()), std::string::npos) << message;
    EXPECT_NE(message.find(problem), std::string::npos) << message;
  }
  EXPECT_TRUE(bytesOf(path) == before) << path << " was changed";
}

}  // namespace

TEST(Session, EveryStoredQuantityRoundTripsExactly) {
  const auto path = writtenSession("roundtrip.rotorstudy");
  auto s = Session::open(path, true);
  EXPECT_TRUE(s.readOnly());
  EXPECT_EQ(s.study().name, "session test");
  EXPECT_EQ(study::writeStudy(s.study()), study::writeStudy(smallStudy()));
  const auto runs = s.runs();
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].status, "running");
  EXPECT_EQ(runs[0].seed, 99u);
  EXPECT_EQ(runs[0].population, 3);
  EXPECT_EQ(runs[0].last_generation, 1);
  EXPECT_EQ(runs[0].model_key, "0123456789abcdef");
  const auto generations = s.generations(runs[0].id, true);
  ASSERT_EQ(generations.size(), 2u);
  const auto p = progress(1);
  const auto& g = generations[1];
  EXPECT_EQ(g.best, p.best_objective);
  EXPECT_EQ(g.worst, std::numeric_limits<double>::infinity());
  EXPECT_EQ(g.stall, 1);
  EXPECT_EQ(g.best_genes, p.report.best_genome);
  EXPECT_EQ(g.population, p.report.population);
  EXPECT_EQ(g.fitness, p.report.fitness);
  EXPECT_EQ(g.best_normalized,
            std::vector<double>(p.best.normalized.begin(), p.best.normalized.end()));

  study::EvaluationCache cache;
  EXPECT_EQ(s.loadCache(cache), 4u);  // two batches of two distinct designs
  for (const auto& stored : p.batch) {
    const auto r = cache.find("0123456789abcdef", stored.design);
    ASSERT_TRUE(r.has_value());
    EXPECT_EQ(r->converged, stored.converged);
    EXPECT_EQ(r->failure, stored.failure);
    EXPECT_EQ(r->normalized, stored.normalized);
    EXPECT_EQ(r->steady, stored.steady);
    EXPECT_EQ(r->trim.residual, stored.trim.residual);
    EXPECT_EQ(r->trim.controls.theta1s, stored.trim.controls.theta1s);
    EXPECT_EQ(r->trim.tail_thrust, stored.trim.tail_thrust);
    EXPECT_EQ(r->wall_ms, stored.wall_ms);
    EXPECT_EQ(r->trim_iterations, stored.trim_iterations);
  }
  const auto responses = s.responses(runs[0].id);
  ASSERT_EQ(responses.size(), 1u);
  EXPECT_EQ(responses[0].label, "baseline");
  EXPECT_EQ(responses[0].tip_torsion, (std::vector<double>{0.001, 0.002, 0.003}));
  EXPECT_EQ(responses[0].hub_loads[2][5], 18.0);
  EXPECT_THROW(s.run(42), DatabaseError);
}

TEST(Session, ReplayedGenerationReplacesTheStoredOne) {
  const auto path = writtenSession("replay.rotorstudy");
  auto s = Session::open(path);
  auto again = progress(1);
  again.best_objective = 0.5;
  s.recordGeneration(1, again);
  const auto generations = s.generations(1);
  ASSERT_EQ(generations.size(), 2u);
  EXPECT_EQ(generations[1].best, 0.5);
}

TEST(Session, CreateNeverOverwritesAFile) {
  const auto path = writtenSession("existing.rotorstudy");
  const std::string before = bytesOf(path);
  EXPECT_THROW(Session::create(path, smallStudy()), DatabaseError);
  EXPECT_TRUE(bytesOf(path) == before);
}

TEST(Session, FilesThatAreNotSessionsAreRefusedUntouched) {
  const auto random = tempPath("random.rotorstudy");
  {
    std::ofstream out(random, std::ios::binary);
    for (int i = 0; i < 8192; ++i)
      out.put(static_cast<char>((i * 7919 + 13) % 251));
  }
  expectRefused(random, "");

  const auto foreign = tempPath("foreign.rotorstudy");
  {
    database::Connection db(foreign, database::Connection::Mode::Create);
    db.execute("CREATE TABLE notes(text TEXT); INSERT INTO notes VALUES ('hello')");
    db.execute("PRAGMA journal_mode=DELETE");
  }
  expectRefused(foreign, "not a RotorStudio study session");

  const auto newer = writtenSession("newer.rotorstudy");
  {
    database::Connection db(newer, database::Connection::Mode::ReadWrite);
    db.execute("PRAGMA user_version=99");
    db.execute("PRAGMA journal_mode=DELETE");
  }
  expectRefused(newer, "newer");

  const auto empty = tempPath("empty.rotorstudy");
  std::ofstream(empty).close();
  expectRefused(empty, "empty database");

  const auto truncated = writtenSession("truncated.rotorstudy");
  {
    database::Connection db(truncated, database::Connection::Mode::ReadWrite);
    db.execute("PRAGMA journal_mode=DELETE");  // fold the WAL into the file
  }
  fs::resize_file(truncated, fs::file_size(truncated) / 2);
  expectRefused(truncated, "");

  EXPECT_THROW(Session::open(tempPath("missing.rotorstudy")), DatabaseError);
  EXPECT_THROW(Session::open(fs::temp_directory_path()), DatabaseError);
}

TEST(Session, ReadOnlySessionReadsButDoesNotWrite) {
  const auto path = writtenSession("readonly.rotorstudy");
  {
    database::Connection db(path, database::Connection::Mode::ReadWrite);
    db.execute("PRAGMA journal_mode=DELETE");
  }
  const std::string before = bytesOf(path);
  auto s = Session::open(path, true);
  EXPECT_EQ(s.runs().size(), 1u);
  EXPECT_THROW(s.beginRun(smallStudy(), "key"), DatabaseError);
  EXPECT_TRUE(bytesOf(path) == before);
  if (::geteuid() != 0) {  // root may write any file, so the mode bits only bind other users
    fs::permissions(path, fs::perms::owner_read);
    auto opened = Session::open(path);
    EXPECT_TRUE(opened.readOnly());
    fs::permissions(path, fs::perms::owner_read | fs::perms::owner_write);
  }
}

// tests/database/fixtures/session_v1.rotorstudy was written by the version-1 schema (one run of
// two generations); opening it migrates it to the current version with its data intact.
TEST(Session, VersionOneFixtureMigrates) {
  const auto path = tempPath("v1.rotorstudy");
  fs::copy_file(
      std::string(ROTORSTUDIO_SOURCE_DIR) + "/tests/database/fixtures/session_v1.rotorstudy", path);
  {
    database::Connection db(path, database::Connection::Mode::ReadOnly);
    EXPECT_EQ(database::schemaVersion(db), 1);
  }
  auto s = Session::open(path);
  EXPECT_EQ(database::schemaVersion(s.connection()), database::kSchemaVersion);
  ASSERT_EQ(s.runs().size(), 1u);
  EXPECT_EQ(s.generations(1).size(), 2u);
  EXPECT_TRUE(s.responses(1).empty());  // the table version 2 added
  EXPECT_EQ(s.connection().queryText("PRAGMA integrity_check"), "ok");
  // A read-only copy of an old session cannot be upgraded, and says so.
  const auto ro = tempPath("v1-readonly.rotorstudy");
  fs::copy_file(
      std::string(ROTORSTUDIO_SOURCE_DIR) + "/tests/database/fixtures/session_v1.rotorstudy", ro);
  EXPECT_THROW(Session::open(ro, true), DatabaseError);
}

TEST(Session, ReaderReadsWhileAWriterWrites) {
  const auto path = writtenSession("concurrent.rotorstudy");
  std::atomic<bool> done{false}, reader_ended{false};
  std::atomic<int> reads{0};
  std::string reader_error;
  std::thread reader([&] {
    try {
      auto s = Session::open(path, true);
      std::size_t last = 0;
      while (!done) {
        const std::size_t now = s.generations(1).size();
        if (now < last)
          reader_error = "generations went backwards";
        last = now;
        ++reads;
      }
    } catch (const std::exception& e) {
      reader_error = e.what();
    }
    reader_ended = true;
  });
  // The writer waits for the reader (a loaded machine may not schedule it before the writes are
  // done): once before writing and once halfway, so that reads happen between writes.
  const auto waitForReadsAbove = [&](int count) {
    const auto start = std::chrono::steady_clock::now();
    while (reads.load() <= count && !reader_ended &&
           std::chrono::steady_clock::now() - start < std::chrono::seconds(60))
      std::this_thread::yield();
  };
  int halfway = 0;
  {
    auto writer = Session::open(path);
    waitForReadsAbove(0);
    for (int g = 2; g < 40; ++g) {
      writer.recordGeneration(1, progress(g));
      if (g == 20) {
        halfway = reads.load();
        waitForReadsAbove(halfway);
      }
    }
  }
  const int after_halfway = reads.load();
  done = true;
  reader.join();
  EXPECT_EQ(reader_error, "");
  EXPECT_GT(after_halfway, halfway) << "no read between the writes";
  EXPECT_EQ(Session::open(path, true).generations(1).size(), 40u);
}

// Save As: the copy (SQLite's backup API, from a read-only session) reopens with the same runs,
// generations and study; an existing target is refused untouched, and a target in a folder that
// does not exist gives a DatabaseError naming it and leaves no file.
TEST(Session, BackupCopiesTheWholeSession) {
  const auto path = writtenSession("backup-source.rotorstudy");
  const auto copy = tempPath("backup-copy.rotorstudy");
  {
    auto source = Session::open(path, true);
    source.backupTo(copy);
  }
  auto original = Session::open(path, true);
  auto copied = Session::open(copy, true);
  ASSERT_EQ(copied.runs().size(), original.runs().size());
  EXPECT_EQ(copied.runs()[0].best_objective, original.runs()[0].best_objective);
  EXPECT_EQ(copied.generations(1).size(), 2u);
  EXPECT_EQ(study::writeStudy(copied.study()), study::writeStudy(original.study()));
  EXPECT_EQ(copied.responses(1).size(), 1u);

  const std::string before = bytesOf(copy);
  EXPECT_THROW(original.backupTo(copy), DatabaseError);
  EXPECT_TRUE(bytesOf(copy) == before);

  const fs::path broken = fs::temp_directory_path() / "rotorstudio-no-such-folder" / "x.rotorstudy";
  try {
    original.backupTo(broken);
    ADD_FAILURE() << broken << " was written";
  } catch (const DatabaseError& e) {
    EXPECT_NE(std::string(e.what()).find(broken.string()), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(broken));
}
