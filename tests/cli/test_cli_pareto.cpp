// A pareto run end to end on the coarse shipped rotor (population 8): `optimize --json` and
// `report --run N --json` carry the same final front, named by the study's objectives, and the
// text report prints it; a run stopped after generation 1 and resumed to generation 3 (on another
// thread count) ends with the uninterrupted run's front bit for bit.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "run_cli.hpp"
#include "support/coarse_rotor_json.hpp"

using rotorstudio::test::runCli;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

fs::path freshFolder() {
  const fs::path dir = fs::temp_directory_path() / "rotorstudio-cli-pareto";
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Fz against the blade mass over EIy, EIz and the mass (GJ fixed), NSGA-II of population 8.
fs::path writeStudy(const fs::path& dir, int generations, int threads) {
  const json study = {
      {"format", "rotorstudio.study/1"},
      {"name", "pareto"},
      {"rotor", rotorstudio::test::coarseShippedRotorJson()},
      {"variables",
       {{{"name", "GJ"}, {"active", false}, {"lower", 0.004305}, {"upper", 0.007995}}}},
      {"objective", {{"kind", "pareto"}, {"objectives", {"Fz", "mass"}}}},
      {"optimizer",
       {{"kind", "nsga2"},
        {"population", 8},
        {"generations", generations},
        {"seed", 5},
        {"threads", threads}}}};
  const fs::path path = dir / ("pareto_" + std::to_string(generations) + ".study.json");
  std::ofstream(path) << study.dump(2);
  return path;
}

json parsed(const rotorstudio::test::CliResult& r) {
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return json::parse(r.out);
}

}  // namespace

TEST(CliPareto, OptimizeAndReportCarryTheFinalFrontAndAResumeEndsOnIt) {
  const fs::path dir = freshFolder();
  const fs::path whole_db = dir / "whole.rotorstudy";
  const json whole = parsed(runCli("optimize --study " + writeStudy(dir, 3, 2).string() + " --db " +
                                   whole_db.string() + " --json"));
  ASSERT_TRUE(whole.contains("front")) << whole.dump();
  EXPECT_EQ(whole["front_objectives"], json({"Fz", "mass"}));
  const json& front = whole["front"];
  ASSERT_GE(front.size(), 1u);
  for (const json& p : front) {
    ASSERT_EQ(p["design"].size(), 4u);
    ASSERT_EQ(p["objectives"].size(), 2u);
    // The mass objective is the design's mass over the baseline's.
    EXPECT_GT(p["objectives"][1].get<double>(), 0.79);
    EXPECT_LT(p["objectives"][1].get<double>(), 1.21);
  }
  // The best is the front's lowest first objective.
  EXPECT_EQ(whole["best"]["objective"], front[0]["objectives"][0]);

  const json report = parsed(runCli("report --db " + whole_db.string() + " --run 1 --json"));
  EXPECT_EQ(report["front"], front);
  EXPECT_EQ(report["front_objectives"], json({"Fz", "mass"}));
  EXPECT_EQ(report["run"]["best_objective"], front[0]["objectives"][0]);
  const auto text = runCli("report --db " + whole_db.string() + " --run 1");
  EXPECT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("front of " + std::to_string(front.size()) + " designs"),
            std::string::npos)
      << text.out;
  EXPECT_NE(text.out.find("Fz 4/rev / baseline"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("mass / baseline"), std::string::npos) << text.out;

  // Stopped after generation 1 (a run of 1 generation), then resumed to 3 on one thread.
  const fs::path part_db = dir / "part.rotorstudy";
  parsed(runCli("optimize --study " + writeStudy(dir, 1, 1).string() + " --db " + part_db.string() +
                " --json"));
  const json resumed = parsed(
      runCli("optimize --db " + part_db.string() + " --resume --generations 3 --threads 1 --json"));
  EXPECT_EQ(resumed["front"], front);
  EXPECT_EQ(resumed["best"], whole["best"]);
  EXPECT_EQ(parsed(runCli("report --db " + part_db.string() + " --run 1 --json"))["front"], front);
}
