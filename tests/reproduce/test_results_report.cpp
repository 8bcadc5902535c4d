// The reproduction's report (app/cli/results_report.hpp) on a reproduction built in code: the
// best run per case over every optimizer, the share of the best reduction each run reached, and
// the paper's conclusions judged on the paper's GA and on the best design found.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

#include "../app/cli/results_report.hpp"

namespace rotorstudio::cli {
namespace {

CaseRun run(int case_number, const char* optimizer, std::uint64_t seed, bool primary, long long id,
            double baseline_objective, double best_objective, std::array<double, 6> reduction) {
  CaseRun r;
  r.case_number = case_number;
  r.optimizer = optimizer;
  r.seed = seed;
  r.primary = primary;
  r.run_id = id;
  r.status = "completed";
  r.objective = case_number == 1 ? "euclidean" : "minmax";
  r.inflow = case_number == 3 ? "free_wake" : "linear";
  r.population = 20;
  r.generations = 30;
  r.baseline_design = {0.0106, 0.0268, 0.0053, 1.0};
  r.best_design = {0.0106 * (1.0 + 0.01 * static_cast<double>(id)), 0.0268, 0.0053, 1.0};
  r.baseline_objective = baseline_objective;
  r.best_objective = best_objective;
  r.reduction = reduction;
  return r;
}

CrossEvaluation cross(long long from_run, int from_case, const char* inflow,
                      std::array<double, 6> reduction) {
  CrossEvaluation c;
  c.label = "run " + std::to_string(from_run) + ", " + inflow;
  c.from_case = from_case;
  c.from_run = from_run;
  c.inflow = inflow;
  c.converged = true;
  c.reduction = reduction;
  return c;
}

// Case I: the reference optimizer beats the GA; case II: the GA's study seed is in a poor basin,
// another seed and the reference find the better one; case III: the GA's study seed is best.
Reproduction made() {
  Reproduction r;
  r.runs = {run(1, "paper_ga", 1, true, 1, 0.05, 0.035, {30, 30, 30, 30, 30, 30}),
            run(1, "cmaes", 1, false, 2, 0.05, 0.030, {40, 40, 40, 40, 40, 40}),
            run(2, "paper_ga", 2, true, 3, 1.0, 0.93, {7, 8, 9, 10, 11, 12}),
            run(2, "paper_ga", 3, false, 4, 1.0, 0.80, {20, 21, 22, 23, 24, 25}),
            run(2, "cmaes", 2, false, 5, 1.0, 0.775, {22.5, 23, 24, 25, 26, 27}),
            run(3, "paper_ga", 3, true, 6, 1.0, 0.85, {15, 15, 15, 15, 15, 15}),
            run(3, "cmaes", 3, false, 7, 1.0, 0.90, {10, 10, 10, 10, 10, 10})};
  r.cross = {cross(3, 2, "free_wake", {5, 5, -10, 5, 5, -20}),
             cross(6, 3, "linear", {20, 20, 20, 20, 20, 20}),
             cross(5, 2, "free_wake", {5, 5, 5, 5, 5, 5})};
  r.free_wake_ipf = 1.4519;
  r.free_wake_inflow_ratio = 0.9612;
  r.modes = 9;
  return r;
}

std::string readFile(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(ResultsReport, TheBestRunOfACaseIsTheLowestObjectiveOfAnyOptimizer) {
  const Reproduction r = made();
  EXPECT_EQ(r.best(1).run_id, 2);
  EXPECT_EQ(r.best(2).run_id, 5);
  EXPECT_EQ(r.best(3).run_id, 6);  // the primary run when nothing beats it
  EXPECT_EQ(r.crossOf(r.best(2), "free_wake").from_run, 5);
  EXPECT_THROW((void)r.crossOf(r.best(1), "free_wake"), std::out_of_range);
}

TEST(ResultsReport, ConclusionsOnTheBestDesignUseItsCrossEvaluation) {
  const Reproduction r = made();
  const auto ga = testConclusions(r, ConclusionBasis::PaperGa);
  const auto best = testConclusions(r, ConclusionBasis::BestFound);
  ASSERT_EQ(ga.size(), 6u);
  ASSERT_EQ(best.size(), 6u);
  // 2c: the primary case-II optimum raises Fz and Mz with the free wake, the best one does not.
  EXPECT_TRUE(ga[3].holds) << ga[3].evidence;
  EXPECT_FALSE(best[3].holds) << best[3].evidence;
  // 2b: objective reductions 7 % (II, seed 2) < 15 % (III) with the GA; 22.5 % > 15 % at best.
  EXPECT_FALSE(ga[2].holds) << ga[2].evidence;
  EXPECT_TRUE(best[2].holds) << best[2].evidence;
  EXPECT_NE(best[0].evidence.find("cmaes, seed 2"), std::string::npos) << best[0].evidence;
  // 3 is about the GA whatever the basis; no other run beat its case III.
  EXPECT_EQ(ga[5].evidence, best[5].evidence);
  EXPECT_NE(ga[5].evidence.find("No other run of case III"), std::string::npos);
}

TEST(ResultsReport, TheReportGivesTheShareOfTheBestReductionEachRunReached) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("rotorstudio_results_report_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const Reproduction r = made();
  writeResultsMarkdown(r, {}, ReportContext{"rotorstudio-cli reproduce", "today", false}, dir);
  writeResultsJson(r, dir);
  const std::string md = readFile(dir / "results.md");
  // Case II, seed 2: (1 - 0.93) / (1 - 0.775) = 31 % of the best reduction.
  EXPECT_NE(md.find("| 2 | 0.77500 (cmaes, seed 2) | seed 2 | 0.93000 | 7.0 | 31 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| 1 | 0.03000 (cmaes, seed 1) | seed 1 | 0.03500 | 30.0 | 75 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("### On the best design found"), std::string::npos);
  // The free wake's figures are this reproduction's, not text written at some engine version.
  EXPECT_NE(md.find("induced power factor is 1.45 (Munk's minimum is 1)"), std::string::npos);
  EXPECT_NE(md.find("blades 0.96 of Glauert's"), std::string::npos);
  EXPECT_NE(md.find("Modal reduction (9 modes)"), std::string::npos);
  EXPECT_NE(md.find("(here population 20, 30 generations)"), std::string::npos);
  const auto json = nlohmann::json::parse(readFile(dir / "results.json"));
  EXPECT_EQ(json["conclusions"].size(), 6u);
  EXPECT_EQ(json["conclusions_best"].size(), 6u);
  EXPECT_EQ(json["runs"][1]["optimizer"], "cmaes");
  EXPECT_EQ(json["free_wake_baseline"]["induced_power_factor"].get<double>(), 1.4519);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace rotorstudio::cli
