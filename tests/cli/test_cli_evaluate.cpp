// rotorstudio-cli evaluate (docs/interfaces.md): the JSON document of one trimmed evaluation, and
// exit code 2 for bad flags (a wake geometry asked of a model without a wake among them).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "run_cli.hpp"

using nlohmann::json;
using rotorstudio::test::runCli;

TEST(CliEvaluate, BaselineJsonHasTheContractFields) {
  const auto r = runCli("evaluate --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_TRUE(j["converged"].get<bool>());
  for (const char* key : {"theta0_deg", "theta1c_deg", "theta1s_deg", "shaft_tilt_deg",
                          "shaft_roll_deg", "ct", "beta0_deg", "beta1c_deg", "beta1s_deg"}) {
    EXPECT_TRUE(j["trim"].contains(key)) << key;
  }
  for (const char* key : {"Fx", "Fy", "Fz", "Mx", "My", "Mz"}) {
    EXPECT_TRUE(j["hub_loads"]["steady"].contains(key)) << key;
    EXPECT_GT(j["hub_loads"]["vibratory"][key]["normalized"].get<double>(), 0.0) << key;
    EXPECT_EQ(j["hub_loads_azimuth"][key].size(), j["hub_loads_azimuth"]["psi_deg"].size());
  }
  EXPECT_EQ(j["tip_response"]["flap"].size(), 72u);
  EXPECT_EQ(j["inflow"]["model"], "linear");
  EXPECT_GT(j["performance"]["cp"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(j["objectives"]["minmax"].get<double>(), 1.0);
}

TEST(CliEvaluate, BadFlagsExitTwoWithOneLine) {
  for (const char* args :
       {"evaluate --inflow vortex", "evaluate --trim hover", "evaluate --aerodynamics cfd",
        "evaluate --design 1,2", "evaluate --wake-geometry /tmp/never-written.csv",
        "evaluate --rotor /nonexistent.json", "evaluate --design 0,0.0268,0.00615,1",
        "evaluate --design 0.0108,-0.0268,0.00615,1", "evaluate --design 0.0108,0.0268,nan,1",
        "evaluate --design 0.0108,0.0268,0.00615,inf", "evaluate --threads 0",
        "evaluate --threads many"}) {
    const auto r = runCli(args);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_TRUE(r.out.empty()) << args;
  }
}

// Non-convergence is reported, not returned as a result: exit code 1, converged false, the
// reason and the trim residual, and no NaN anywhere in the document.
TEST(CliEvaluate, NonConvergenceExitsOneWithTheResidual) {
  const auto r = runCli("evaluate --json --aerodynamics quasi_steady --max-trim-iterations 1");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const json j = json::parse(r.out);
  EXPECT_FALSE(j["converged"].get<bool>());
  EXPECT_NE(j["failure"].get<std::string>().find("did not converge"), std::string::npos);
  double largest = 0.0;
  for (const auto& v : j["trim"]["residual"])
    largest = std::max(largest, std::abs(v.get<double>()));
  EXPECT_GT(largest, 1e-8);
  // The reason names the largest residual, its equation and the collective reached.
  const std::string failure = j["failure"].get<std::string>();
  EXPECT_NE(failure.find(": largest residual the "), std::string::npos) << failure;
  EXPECT_NE(failure.find(" of the weight, at theta0 "), std::string::npos) << failure;
  EXPECT_EQ(r.out.find("NaN"), std::string::npos);
  EXPECT_EQ(r.out.find("null"), std::string::npos);  // nlohmann writes NaN as null
  EXPECT_EQ(runCli("evaluate --max-trim-iterations 0").exit_code, 2);
}

// --airloads FILE (for comparison with test data): a header row, then one row per output azimuth
// and airload station, finite, with the inflow and the angle of attack of a lifting rotor.
TEST(CliEvaluate, AirloadsCsvHasOneRowPerAzimuthAndStation) {
  const std::string path = ::testing::TempDir() + "rotorstudio_airloads.csv";
  std::remove(path.c_str());
  const auto r = runCli("evaluate --json --airloads " + path);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(path);
  ASSERT_TRUE(in) << path;
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "psi_deg,r,alpha_deg,mach,cl,cd,cm,lambda");
  std::size_t rows = 0;
  double mean_lambda = 0.0, mean_cl = 0.0;
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::stringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');)
      v.push_back(std::stod(cell));
    ASSERT_EQ(v.size(), 8u) << line;
    for (const double value : v)
      ASSERT_TRUE(std::isfinite(value)) << line;
    EXPECT_GE(v[0], 0.0);
    EXPECT_LT(v[0], 360.0);
    EXPECT_GT(v[1], 0.0);
    EXPECT_LE(v[1], 1.0);
    mean_cl += v[4];
    mean_lambda += v[7];
    ++rows;
  }
  // 72 azimuths x (8 + 15) stations of the preset.
  EXPECT_EQ(rows, 72u * 23u);
  EXPECT_GT(mean_cl / static_cast<double>(rows), 0.1);
  EXPECT_GT(mean_lambda / static_cast<double>(rows), 0.0);
  std::remove(path.c_str());
  const auto bad = runCli("evaluate --airloads /nonexistent-folder/airloads.csv");
  EXPECT_EQ(bad.exit_code, 2) << bad.err;
}

// A design is measured against the rotor's baseline design (as a study does): min-max is the
// largest ratio of its 4/rev loads to the baseline's, not 1 (its own loads); a failed
// evaluation has no objective, in the JSON document or in the text.
TEST(CliEvaluate, ADesignsMinMaxIsAgainstTheBaseline) {
  const auto baseline = runCli("evaluate --json --aerodynamics quasi_steady");
  const auto design =
      runCli("evaluate --json --aerodynamics quasi_steady --design 0.0124,0.0306,0.00633,1.16");
  ASSERT_EQ(baseline.exit_code, 0) << baseline.err;
  ASSERT_EQ(design.exit_code, 0) << design.err;
  const json b = json::parse(baseline.out), d = json::parse(design.out);
  double largest = 0.0;
  for (const char* key : {"Fx", "Fy", "Fz", "Mx", "My", "Mz"}) {
    largest = std::max(largest, d["hub_loads"]["vibratory"][key]["normalized"].get<double>() /
                                    b["hub_loads"]["vibratory"][key]["normalized"].get<double>());
  }
  EXPECT_NEAR(d["objectives"]["minmax"].get<double>(), largest, 1e-12);
  EXPECT_GT(std::abs(largest - 1.0), 1e-3);
}

TEST(CliEvaluate, AFailedEvaluationPrintsNoObjective) {
  const auto j = runCli("evaluate --json --aerodynamics quasi_steady --max-trim-iterations 1");
  EXPECT_EQ(j.exit_code, 1) << j.err;
  EXPECT_FALSE(json::parse(j.out).contains("objectives")) << j.out;
  const auto text = runCli("evaluate --aerodynamics quasi_steady --max-trim-iterations 1");
  EXPECT_EQ(text.exit_code, 1) << text.err;
  EXPECT_EQ(text.out.find("objectives"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("NOT trimmed"), std::string::npos) << text.out;
}

// Issue 35 item 6: interior designs of the paper's bounds, evaluated from rest as `evaluate
// --design` and the GUI's Explore do. Both exited 1 after 1.5 and 0.5 s with "the periodic
// response did not converge at the start" (tests/validation/test_cold_start_convergence.cpp).
TEST(CliEvaluate, InteriorDesignsConvergeFromRest) {
  for (const char* design :
       {"0.009167566242278168,0.033976012670580216,0.004346776776608312,1.0983604833589746",
        "0.008061049454071151,0.030368002505282675,0.005943425095254251,0.8008306391254753"}) {
    const auto r = runCli(std::string("evaluate --json --design ") + design);
    ASSERT_EQ(r.exit_code, 0) << design << ": " << r.err << r.out.substr(0, 300);
    EXPECT_TRUE(json::parse(r.out)["converged"].get<bool>()) << design;
  }
}

// --stability (docs/interfaces.md): the Floquet modes of the trimmed baseline, each named by its
// kind, least stable first, and the verdict. The shipped rotor has no structural damping and
// its airloads no pitch-rate moment, so its torsion modes (3.66 and 10.6 /rev) are undamped
// and the verdict is neutral; its flap and lag modes are damped.
TEST(CliEvaluate, StabilityListsTheBladesFloquetModes) {
  const auto r = runCli("evaluate --stability --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json s = json::parse(r.out)["stability"];
  EXPECT_EQ(s["verdict"], "neutral");
  ASSERT_EQ(s["modes"].size(), 9u);  // one complex pair per mode of the 9-mode basis
  double last = 1.0;
  int flap = 0, lag = 0, torsion = 0;
  for (const json& m : s["modes"]) {
    const double decay = m["decay_rate"].get<double>();
    EXPECT_LE(decay, last);
    last = decay;
    const std::string kind = m["kind"];
    (kind == "flap" ? flap : kind == "lag" ? lag : torsion) += 1;
    if (kind == "torsion")
      EXPECT_LT(std::abs(decay), s["neutral_decay_rate"].get<double>() * 10.0);
    else
      EXPECT_LT(decay, -s["neutral_decay_rate"].get<double>()) << m.dump();
  }
  EXPECT_EQ(flap, 4);
  EXPECT_EQ(lag, 3);
  EXPECT_EQ(torsion, 2);
  // The first flap mode, as the modes command finds it (1.125 /rev) less its aerodynamic
  // damping's frequency shift: damped at 1.02 /rev with a damping ratio near gamma / 16.
  const json& first_flap = s["modes"].back();
  EXPECT_EQ(first_flap["kind"], "flap");
  EXPECT_NEAR(first_flap["frequency_per_rev"].get<double>(), 1.02, 0.01);
  EXPECT_NEAR(first_flap["damping_ratio"].get<double>(), 5.2 / 16.0, 0.05);
}
