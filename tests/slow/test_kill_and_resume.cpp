// docs/validation.md item 21: a CLI run killed with SIGKILL at several points leaves a session that
// passes PRAGMA integrity_check, and `optimize --resume` then ends with the same result as an
// uninterrupted run with the same seed, bit for bit. A small, coarse model keeps each run to
// seconds.
#include <gtest/gtest.h>

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "rotorstudio/database/session.hpp"
#include "support/cli_process.hpp"
#include "support/coarse_rotor_json.hpp"

namespace fs = std::filesystem;
using namespace rotorstudio;

namespace {

fs::path workDir() {
  const auto dir = fs::temp_directory_path() / ("rotorstudio-kill-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

// A study of the baseline rotor on a coarse model: two variables, population 4, 4 generations.
fs::path writeStudy(const fs::path& dir) {
  const nlohmann::json rotor = test::coarseShippedRotorJson();
  const nlohmann::json study = {
      {"format", "rotorstudio.study/1"},
      {"name", "kill and resume"},
      {"rotor", rotor},
      {"variables",
       {{{"name", "GJ"}, {"active", false}, {"lower", 0.004305}, {"upper", 0.007995}},
        {{"name", "mass"}, {"active", false}, {"lower", 0.8}, {"upper", 1.2}}}},
      {"objective", {{"kind", "minmax"}}},
      {"ga", {{"population", 4}, {"generations", 4}, {"seed", 11}, {"threads", 1}}}};
  const fs::path path = dir / "kill.study.json";
  std::ofstream(path) << study.dump(2);
  return path;
}

// Runs rotorstudio-cli with `args`; kills it with SIGKILL after `kill_after` if given.
// Returns the exit status (-SIGKILL when killed) and leaves stdout in `out`.
int runCli(const std::vector<std::string>& args, const fs::path& out,
           std::optional<std::chrono::milliseconds> kill_after = std::nullopt) {
  const pid_t child = test::startCli(args, out);
  if (kill_after) {
    std::this_thread::sleep_for(*kill_after);
    ::kill(child, SIGKILL);
  }
  return test::finishCli(child);
}

nlohmann::json readJson(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

}  // namespace

TEST(KillAndResume, ResumedRunsEqualTheUninterruptedRun) {
  const fs::path dir = workDir();
  const fs::path study = writeStudy(dir);
  const auto reference_db = dir / "reference.rotorstudy";
  const auto started = std::chrono::steady_clock::now();
  ASSERT_EQ(runCli({"optimize", "--study", study.string(), "--db", reference_db.string(), "--json"},
                   dir / "reference.json"),
            0);
  const auto reference_run = std::chrono::steady_clock::now() - started;
  const nlohmann::json reference = readJson(dir / "reference.json");
  int killed_mid_run = 0;
  // Kill at fractions of the uninterrupted run's wall time, so that the kills land inside the
  // run however fast this machine and build are (fixed times of 0.7-3.5 s let a faster build
  // finish before most of them).
  for (const double fraction : {0.15, 0.35, 0.6, 0.85}) {
    const int ms = static_cast<int>(
        fraction * std::chrono::duration<double, std::milli>(reference_run).count());
    const auto db = dir / ("killed-" + std::to_string(ms) + ".rotorstudy");
    const int status = runCli({"optimize", "--study", study.string(), "--db", db.string()},
                              dir / "killed.txt", std::chrono::milliseconds(ms));
    if (status == -SIGKILL)
      ++killed_mid_run;
    if (!fs::exists(db))
      continue;  // killed before the session was created: nothing to resume
    {
      auto session = database::Session::open(db, true);
      EXPECT_EQ(session.connection().queryText("PRAGMA integrity_check"), "ok") << ms;
      if (session.runs().empty())
        continue;  // killed before the run's row was written
    }
    ASSERT_EQ(runCli({"optimize", "--db", db.string(), "--resume", "--json"}, dir / "resumed.json"),
              0)
        << "resume after " << ms << " ms";
    const nlohmann::json resumed = readJson(dir / "resumed.json");
    EXPECT_EQ(resumed["best"]["design"], reference["best"]["design"]) << ms;
    EXPECT_EQ(resumed["best"]["objective"], reference["best"]["objective"]) << ms;
    EXPECT_EQ(resumed["evaluations"], reference["evaluations"]) << ms;
    auto session = database::Session::open(db, true);
    EXPECT_EQ(session.runs().back().status, "completed");
    EXPECT_EQ(session.generations(session.runs().back().id).size(), 5u);
  }
  EXPECT_GE(killed_mid_run, 2);  // the test did interrupt runs, not only finished ones
  fs::remove_all(dir);
}
