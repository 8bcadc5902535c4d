// A study over MPI ranks (docs/cluster.md): `mpirun -n N rotorstudio-cli optimize`
// gives the run of a single process, whatever N (1-4, oversubscribed on a 2-core machine) and
// the threads per rank, down to the session's stored tables; a worker rank killed mid-run ends
// the job with the rank named, leaves a sound session holding its finished generations, and a
// resume with another number of ranks completes the run to the uninterrupted result.
#include <gtest/gtest.h>

#include <signal.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "mpi_jobs.hpp"
#include "rotorstudio/database/connection.hpp"
#include "rotorstudio/database/session.hpp"
#include "rotorstudio/database/statement.hpp"
#include "support/coarse_rotor_json.hpp"

namespace fs = std::filesystem;
using namespace rotorstudio;
using test::runJob;

namespace {

fs::path workDir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("rotorstudio-mpi-tests-" + std::to_string(::getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// The shipped rotor on a coarse model: two variables, population 4.
fs::path writeStudy(const fs::path& dir, int generations, int threads) {
  const nlohmann::json rotor = test::coarseShippedRotorJson();
  const nlohmann::json study = {
      {"format", "rotorstudio.study/1"},
      {"name", "over MPI"},
      {"rotor", rotor},
      {"variables",
       {{{"name", "GJ"}, {"active", true}, {"lower", 0.004305}, {"upper", 0.007995}},
        {{"name", "mass"}, {"active", true}, {"lower", 0.8}, {"upper", 1.2}}}},
      {"objective", {{"kind", "minmax"}}},
      {"ga",
       {{"population", 4}, {"generations", generations}, {"seed", 17}, {"threads", threads}}}};
  const fs::path path = dir / "mpi.study.json";
  std::ofstream(path) << study.dump(2);
  return path;
}

// Every stored row of a session that does not depend on when or where it was computed: the
// runs' outcomes, the generations, the individuals and the evaluations (wall times, dates and
// the writing process left out), reals to 17 significant digits, blobs in hex.
std::vector<std::string> storedRows(const fs::path& db) {
  database::Connection c(db, database::Connection::Mode::ReadOnly);
  std::vector<std::string> rows;
  for (const char* sql :
       {"SELECT id, seed, model_key, status, printf('%!.17g', baseline_objective), "
        "printf('%!.17g', best_objective), hex(best_design), evaluations, computed FROM runs "
        "ORDER BY id",
        "SELECT run_id, generation, printf('%!.17g|%!.17g|%!.17g', best, mean, worst), failed, "
        "evaluations, computed, stall, hex(best_genes), hex(best_design), hex(best_normalized) "
        "FROM generations ORDER BY run_id, generation",
        "SELECT run_id, generation, idx, hex(genes), printf('%!.17g', fitness) FROM individuals "
        "ORDER BY run_id, generation, idx",
        "SELECT model_key, hex(design), converged, failure, hex(normalized), hex(steady), "
        "hex(trim), trim_iterations, response_solves FROM evaluations ORDER BY model_key, "
        "design"}) {
    database::Statement q(c, sql);
    while (q.step()) {
      std::string row;
      for (int column = 0; column < q.columns(); ++column)
        row += q.text(column) + "|";
      rows.push_back(row);
    }
  }
  return rows;
}

nlohmann::json outcome(const test::JobResult& r) {
  const nlohmann::json j = nlohmann::json::parse(r.out);
  return {j["best"], j["evaluations"], j["computed_evaluations"], j["status"]};
}

std::string optimize(std::optional<int> ranks, const fs::path& study, const fs::path& db,
                     const fs::path& dir, const std::vector<std::string>& more = {}) {
  std::vector<std::string> args = {"optimize", "--study",   study.string(),
                                   "--db",     db.string(), "--json"};
  args.insert(args.end(), more.begin(), more.end());
  const test::JobResult r = runJob(ranks, args, dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  if (ranks && *ranks > 1) {  // the workers did evaluate candidates
    EXPECT_NE(r.err.find("MPI: " + std::to_string(*ranks) + " ranks"), std::string::npos) << r.err;
  }
  return r.exit_code == 0 ? outcome(r).dump() : std::string();
}

}  // namespace

TEST(MpiStudy, TheSameRunForAnyNumberOfRanksAndThreads) {
  const fs::path dir = workDir("ranks");
  const fs::path study = writeStudy(dir, 4, 1);
  const std::string expected = optimize(std::nullopt, study, dir / "single.rotorstudy", dir);
  ASSERT_FALSE(expected.empty());
  const std::vector<std::string> expected_rows = storedRows(dir / "single.rotorstudy");
  ASSERT_GT(expected_rows.size(), 40u);
  for (const int ranks : {1, 2, 3, 4}) {
    const fs::path db = dir / ("ranks" + std::to_string(ranks) + ".rotorstudy");
    EXPECT_EQ(optimize(ranks, study, db, dir), expected) << ranks << " ranks";
    EXPECT_EQ(storedRows(db), expected_rows) << ranks << " ranks";
  }
  // Hybrid: two ranks of two threads each (a worker is sent two candidates at a time).
  const fs::path hybrid = dir / "hybrid.rotorstudy";
  EXPECT_EQ(optimize(2, study, hybrid, dir, {"--threads", "2"}), expected);
  EXPECT_EQ(storedRows(hybrid), expected_rows);
}

TEST(MpiStudy, AKilledWorkerEndsTheJobAndAResumeWithOtherRanksCompletesTheRun) {
  const fs::path dir = workDir("killed");
  const fs::path study = writeStudy(dir, 24, 1);
  const std::string expected = optimize(std::nullopt, study, dir / "reference.rotorstudy", dir);
  ASSERT_FALSE(expected.empty());

  const fs::path db = dir / "killed.rotorstudy";
  test::BackgroundJob job(3, {"optimize", "--study", study.string(), "--db", db.string()}, dir);
  // Rank 1 killed once two generations are stored.
  bool killed = false;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!killed && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (!fs::exists(db))
      continue;
    try {
      database::Connection c(db, database::Connection::Mode::ReadOnly);
      if (c.queryInteger("SELECT count(*) FROM generations") < 2)
        continue;
    } catch (const database::DatabaseError&) {  // being created: looked at again
      continue;
    }
    if (const auto worker = job.rankPid(1)) {
      ASSERT_EQ(::kill(*worker, SIGKILL), 0);
      killed = true;
    }
  }
  const test::JobResult ended = job.wait();
  ASSERT_TRUE(killed) << ended.err;
  EXPECT_NE(ended.exit_code, 0);
  EXPECT_NE(ended.err.find("rank 1"), std::string::npos) << ended.err;
  std::cout << "the job's end, as mpirun says it:\n" << ended.err << '\n';
  {
    auto session = database::Session::open(db, true);
    EXPECT_EQ(session.connection().queryText("PRAGMA integrity_check"), "ok");
    ASSERT_EQ(session.runs().size(), 1u);
    EXPECT_EQ(session.runs()[0].status, "interrupted");
    const auto stored = session.generations(session.runs()[0].id).size();
    EXPECT_GE(stored, 2u);
    EXPECT_LT(stored, 25u);
  }
  const test::JobResult resumed =
      runJob(2, {"optimize", "--db", db.string(), "--resume", "--json"}, dir);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(outcome(resumed).dump(), expected);
  auto session = database::Session::open(db, true);
  EXPECT_EQ(session.runs().back().status, "completed");
  EXPECT_EQ(session.generations(session.runs().back().id).size(), 25u);
}
