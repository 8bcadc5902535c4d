// `report --follow`: started while another process writes a run, it prints every
// generation of it exactly once, in order, the ones committed before it started included, and
// ends with the run's final status when the writer finishes.
#include <gtest/gtest.h>

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "rotorstudio/database/connection.hpp"
#include "support/cli_process.hpp"
#include "support/coarse_rotor_json.hpp"

namespace fs = std::filesystem;
using namespace rotorstudio;

TEST(ReportFollow, SeesEveryGenerationOfARunAnotherProcessWrites) {
  const fs::path dir =
      fs::temp_directory_path() / ("rotorstudio-follow-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const nlohmann::json study = {
      {"format", "rotorstudio.study/1"},
      {"name", "followed"},
      {"rotor", test::coarseShippedRotorJson()},
      {"variables",
       {{{"name", "GJ"}, {"active", true}, {"lower", 0.004305}, {"upper", 0.007995}},
        {{"name", "mass"}, {"active", true}, {"lower", 0.8}, {"upper", 1.2}}}},
      {"objective", {{"kind", "minmax"}}},
      {"ga", {{"population", 4}, {"generations", 12}, {"seed", 3}, {"threads", 1}}}};
  const fs::path study_file = dir / "follow.study.json", db = dir / "followed.rotorstudy";
  std::ofstream(study_file) << study.dump();
  const pid_t writer = test::startCli(
      {"optimize", "--study", study_file.string(), "--db", db.string()}, dir / "writer.txt");
  // Followed once the run's row is there (the session is created whole, then the run begins).
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  for (;;) {
    ASSERT_LT(std::chrono::steady_clock::now(), deadline);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    if (!fs::exists(db))
      continue;
    database::Connection c(db, database::Connection::Mode::ReadOnly);
    if (c.queryInteger("SELECT count(*) FROM runs") > 0)
      break;
  }
  const pid_t follower =
      test::startCli({"report", "--db", db.string(), "--follow", "--json"}, dir / "follow.jsonl");
  ASSERT_EQ(test::finishCli(writer), 0);
  ASSERT_EQ(test::finishCli(follower), 0);

  std::ifstream in(dir / "follow.jsonl");
  std::vector<nlohmann::json> lines;
  for (std::string line; std::getline(in, line);)
    lines.push_back(nlohmann::json::parse(line));
  ASSERT_GE(lines.size(), 3u);
  EXPECT_EQ(lines.front()["following"]["status"], "running");
  std::vector<int> generations;
  for (std::size_t i = 1; i + 1 < lines.size(); ++i)
    generations.push_back(lines[i]["generation"]["generation"].get<int>());
  std::vector<int> every(13);
  for (int g = 0; g <= 12; ++g)
    every[static_cast<std::size_t>(g)] = g;
  EXPECT_EQ(generations, every);
  EXPECT_EQ(lines.back()["ended"]["status"], "completed");
  EXPECT_EQ(lines.back()["ended"]["best_objective"], lines[lines.size() - 2]["generation"]["best"]);
  fs::remove_all(dir);
}
