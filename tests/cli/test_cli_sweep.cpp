// rotorstudio-cli sweep: 4/rev hub loads over a range of advance ratio or CT/sigma,
// each point warm-started from the one before; a warm start saves time and changes nothing a
// user reads (the point equals `evaluate` at that flight condition, from rest).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

#include "run_cli.hpp"

using nlohmann::json;
using rotorstudio::test::runCli;

namespace {

const char* const kLoads[] = {"Fx", "Fy", "Fz", "Mx", "My", "Mz"};

TEST(CliSweep, AWarmStartedPointIsTheEvaluationFromRest) {
  const auto r = runCli("sweep --param advance_ratio=0.2:0.3:0.1 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["parameter"], "advance_ratio");
  ASSERT_EQ(j["points"].size(), 2u);
  EXPECT_EQ(j["points"][0]["advance_ratio"].get<double>(), 0.2);
  EXPECT_EQ(j["points"][1]["advance_ratio"].get<double>(), 0.3);
  EXPECT_FALSE(j["points"][0]["warm_started"].get<bool>());
  EXPECT_TRUE(j["points"][1]["warm_started"].get<bool>());
  // The shipped rotor flies mu = 0.3: `evaluate` from rest.
  const auto e = runCli("evaluate --json");
  ASSERT_EQ(e.exit_code, 0) << e.err;
  const json cold = json::parse(e.out)["hub_loads"]["vibratory"];
  const json warm = j["points"][1]["hub_loads"]["vibratory"];
  for (const char* load : kLoads) {
    const double expected = cold[load]["normalized"].get<double>();
    // Both converge to the trim tolerance (1e-8 of the weight) from different starts.
    EXPECT_NEAR(warm[load]["normalized"].get<double>(), expected, 1e-6 * expected) << load;
  }
  // The loads grow with speed (the 4/rev vibration of a rotor in forward flight).
  EXPECT_GT(warm["Fz"]["normalized"].get<double>(),
            j["points"][0]["hub_loads"]["vibratory"]["Fz"]["normalized"].get<double>());
}

TEST(CliSweep, TheCsvHasAUnitInEveryColumnAndARowPerPoint) {
  const std::string file = "/tmp/rotorstudio_sweep_" + std::to_string(::getpid()) + ".csv";
  const auto r = runCli("sweep --param ct_over_sigma=0.06:0.08:0.02 --csv " + file);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(file);
  std::string header, line;
  std::getline(in, header);
  int rows = 0;
  while (std::getline(in, line))
    ++rows;
  std::remove(file.c_str());
  EXPECT_EQ(rows, 2);
  EXPECT_EQ(header.rfind("ct_over_sigma,converged,warm_started,theta0_deg,", 0), 0u) << header;
  EXPECT_NE(header.find("Fz_4rev_model_units"), std::string::npos) << header;
  EXPECT_NE(header.find("Mz_4rev_normalised"), std::string::npos) << header;
}

TEST(CliSweep, BadRangesExitTwoWithOneLine) {
  for (const char* args :
       {"sweep", "sweep --param advance_ratio", "sweep --param speed=0.1:0.2:0.1",
        "sweep --param advance_ratio=0.1:0.2:0", "sweep --param advance_ratio=0.3:0.1:0.1",
        "sweep --param advance_ratio=0.1:0.9:0.1", "sweep --param advance_ratio=0:0.5:0.001",
        "sweep --param ct_over_sigma=0.1:x:0.1",
        "sweep --param advance_ratio=0.1:0.2:0.1 --threads 0"}) {
    const auto r = runCli(args);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
  }
}

}  // namespace
