// rotorstudio-cli reproduce --quick: what must hold whatever the physics concludes.
// Every run completes and is no worse than its baseline objective (the baseline starts in the
// initial population, StudyRunner; whether 104 evaluations find a better design is the
// physics': at engine 0.3.6 the free-wake case III quick run does not); a min-max optimum below 1
// has all six loads below the baseline's; every cross-evaluated number is what `evaluate` gives for
// that design and inflow; the report has every table and figure. The paper's conclusions are not
// asserted: they are findings of the report. Label `reproduce` (a few minutes).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

#include "cli/run_cli.hpp"

using nlohmann::json;
using rotorstudio::test::runCli;

namespace {

const char* const kLoads[] = {"Fx", "Fy", "Fz", "Mx", "My", "Mz"};

std::string readFile(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void expectRunsImprove(const json& r) {
  ASSERT_EQ(r["runs"].size(), 3u);
  for (const json& run : r["runs"]) {
    EXPECT_EQ(run["status"], "completed") << run.dump();
    EXPECT_LE(run["best_objective"].get<double>(), run["baseline_objective"].get<double>())
        << run.dump();
    if (run["objective"] == "minmax" && run["best_objective"].get<double>() < 1.0) {
      for (const char* load : kLoads) {
        EXPECT_LT(run["best_normalized"][load].get<double>(),
                  run["baseline_normalized"][load].get<double>())
            << load << " of " << run.dump();
      }
    }
  }
}

void expectCrossEvaluationsAsEvaluate(const json& r) {
  ASSERT_EQ(r["cross"].size(), 2u);
  for (const json& c : r["cross"]) {
    ASSERT_TRUE(c["converged"].get<bool>()) << c.dump();
    const json& x = c["design"];
    std::ostringstream args;
    args.precision(17);
    args << "evaluate --aerodynamics unsteady --inflow " << c["inflow"].get<std::string>()
         << " --design " << x[0].get<double>() << ',' << x[1].get<double>() << ','
         << x[2].get<double>() << ',' << x[3].get<double>() << " --json";
    const auto e = runCli(args.str());
    ASSERT_EQ(e.exit_code, 0) << args.str() << ": " << e.err;
    const json v = json::parse(e.out)["hub_loads"]["vibratory"];
    for (const char* load : kLoads) {
      const double expected = v[load]["normalized"].get<double>();
      // Not bit for bit: the study's rotor has been through its JSON once, and an angle given in
      // degrees comes back within an ulp (15 deg -> 14.999999999999998 deg), which moves the
      // loads by about 1e-11 relative. Anything beyond round-off is a different computation.
      EXPECT_NEAR(c["normalized"][load].get<double>(), expected, 1e-9 * expected)
          << c["label"] << " " << load;
    }
  }
}

void expectEveryTableAndFigure(const json& r, const std::filesystem::path& dir) {
  const std::string md = readFile(dir / "results.md");
  for (const char* heading :
       {"## Runs", "## The paper's numbers beside ours",
        "### Case I:", "### Case II:", "### Case III:", "## Cross-evaluations",
        "## The paper's conclusions, tested", "## Modelling differences", "## Figures"}) {
    EXPECT_NE(md.find(heading), std::string::npos) << heading;
  }
  EXPECT_EQ(r["conclusions"].size(), 6u);
  const char* figures[] = {"fig01_case1_reductions",
                           "fig02_case2_reductions",
                           "fig03_case2_optimum_free_wake",
                           "fig04_case3_reductions",
                           "fig05_case3_optimum_linear",
                           "fig06_designs",
                           "fig07_tip_flap",
                           "fig08_tip_lag",
                           "fig09_tip_torsion",
                           "fig10_hub_My",
                           "fig11_hub_Mx",
                           "fig12_hub_Fz"};
  const bool png = md.find(".png)") != std::string::npos;
  for (const char* f : figures) {
    EXPECT_GT(std::filesystem::file_size(dir / (std::string(f) + ".csv")), 20u) << f;
    EXPECT_NE(md.find(std::string(f) + ".csv"), std::string::npos) << f;
    if (png) {
      EXPECT_GT(std::filesystem::file_size(dir / (std::string(f) + ".png")), 1000u) << f;
    }
  }
#if ROTORSTUDIO_EXPECT_PNG
  EXPECT_TRUE(png) << "a build with Qt renders the figures";
#endif
}

// One reproduction (minutes), checked three ways.
TEST(Reproduce, QuickRunsCrossEvaluatesAndReports) {
  // A folder of this process's own, so that two checkouts testing at once do not share it.
  const auto dir = std::filesystem::temp_directory_path() /
                   ("rotorstudio_reproduce_quick_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  // Without the reference optimizer's runs, which would double the free-wake case's minutes; the
  // report's handling of them is ResultsReport's.
  const auto result =
      runCli("reproduce --quick --no-reference --threads 2 --json --out " + dir.string());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const json r = json::parse(readFile(dir / "results.json"));
  EXPECT_EQ(json::parse(result.out), r) << "--json prints results.json's document";
  {
    SCOPED_TRACE("runs");
    expectRunsImprove(r);
  }
  {
    SCOPED_TRACE("cross-evaluations");
    expectCrossEvaluationsAsEvaluate(r);
  }
  {
    SCOPED_TRACE("report");
    expectEveryTableAndFigure(r, dir);
  }
  std::filesystem::remove_all(dir);
}

TEST(Reproduce, BadFlagsExitTwoWithOneLine) {
  for (const char* args : {"reproduce --seeds 0", "reproduce --threads 0",
                           "reproduce --out /proc/not-a-directory", "reproduce --bogus"}) {
    const auto r = runCli(args);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
  }
}

}  // namespace
