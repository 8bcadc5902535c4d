// rotorstudio-cli optimize (docs/interfaces.md): the result document of a (tiny) run with progress
// on stderr, and exit code 2 with one line for every bad flag or study file.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "run_cli.hpp"

using nlohmann::json;
using rotorstudio::test::runCli;

TEST(CliOptimize, TinyRunPrintsTheContractFields) {
  const auto r = runCli("optimize --case 2 --population 2 --generations 0 --threads 1 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["status"], "completed");
  EXPECT_EQ(j["generations"], 0);
  EXPECT_EQ(j["evaluations"], 2);
  EXPECT_EQ(j["best"]["design"].size(), 4u);
  EXPECT_TRUE(j["best"]["objective"].get<double>() > 0.0);
  for (const char* key : {"Fx", "Fy", "Fz", "Mx", "My", "Mz"})
    EXPECT_TRUE(j["best"]["reduction_percent"].contains(key)) << key;
  EXPECT_DOUBLE_EQ(j["baseline"]["objective"].get<double>(), 1.0);
  EXPECT_GT(j["wall_s"].get<double>(), 0.0);
  EXPECT_NE(r.err.find("generation   0"), std::string::npos) << r.err;
}

TEST(CliOptimize, OptimizerFlagRunsTheNamedOptimizer) {
  const auto r = runCli(
      "optimize --case 2 --optimizer cmaes --population 5 --generations 0 --threads 1 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["status"], "completed");
  EXPECT_EQ(j["evaluations"], 5);
  EXPECT_LE(j["best"]["objective"].get<double>(), 1.0);  // the baseline is in the population
  EXPECT_NE(r.err.find(": cmaes, population 5, 0 generations"), std::string::npos) << r.err;
}

// The shipped constrained preset: case II over three flight conditions with frequency placement
// and an inertia floor; the best design's constraints in the result, the progress lines counting
// the infeasible candidates.
TEST(CliOptimize, TheConstrainedPresetReportsItsBestsConstraints) {
  const auto r = runCli(
      "optimize --preset case2_constrained --population 5 --generations 0 --threads 2 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["evaluations"], 5);
  EXPECT_DOUBLE_EQ(j["baseline"]["objective"].get<double>(), 1.0);  // the worst of three J = 1
  ASSERT_EQ(j["best"]["constraints"].size(), 2u);
  EXPECT_EQ(j["best"]["constraints"][0]["name"], "frequency_placement");
  EXPECT_EQ(j["best"]["constraints"][0]["unit"], "/rev");
  EXPECT_EQ(j["best"]["constraints"][0]["lower"], 0.2);
  EXPECT_TRUE(j["best"]["constraints"][0]["upper"].is_null());
  EXPECT_EQ(j["best"]["constraints"][1]["name"], "rotational_inertia");
  EXPECT_TRUE(j["best"]["feasible"].get<bool>());  // the baseline is feasible and competes
  EXPECT_NE(r.err.find("infeasible "), std::string::npos) << r.err;
}

TEST(CliOptimize, BadFlagsAndStudiesExitTwoWithOneLine) {
  const auto dir = std::filesystem::temp_directory_path() / "rotorstudio_cli_optimize_test";
  std::filesystem::create_directories(dir);
  const auto write = [&dir](const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return (dir / name).string();
  };
  const std::string not_json = write("broken.study.json", "{\"format\": ");
  const std::string bad_bound = write(
      "bound.study.json", R"({"format": "rotorstudio.study/1", "rotor": "missing.rotor.json"})");
  for (const std::string& args :
       {std::string("optimize"), std::string("optimize --case 4"),
        std::string("optimize --case 1 --study x.study.json"),
        std::string("optimize --case 2 --population 1"), std::string("optimize --case 2 --seed -3"),
        std::string("optimize --case 2 --threads 0"),
        std::string("optimize --case 2 --generations -1"),
        std::string("optimize --case 2 --optimizer cma"),
        std::string("optimize --case 2 --optimizer de --population 6"),
        std::string("optimize --study /nonexistent.study.json"), "optimize --study " + not_json,
        std::string("optimize --preset case9"), std::string("optimize --preset case2 --case 2"),
        "optimize --study " + bad_bound}) {
    const auto r = runCli(args);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << args;
  }
  std::filesystem::remove_all(dir);
}

// A seed beyond the study file's range [0, 2^31 - 1] is refused, not clamped (item 10:
// 99999999999999999999999 ran as seed 9223372036854775807).
TEST(CliOptimize, ASeedOutOfRangeIsRefused) {
  for (const char* seed : {"99999999999999999999999", "2147483648"}) {
    const auto r =
        runCli(std::string("optimize --case 2 --population 2 --generations 0 --seed ") + seed);
    EXPECT_EQ(r.exit_code, 2) << seed << ": " << r.err;
    EXPECT_NE(r.err.find("--seed"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("2147483647"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
}
