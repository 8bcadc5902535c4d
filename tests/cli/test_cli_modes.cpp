// rotorstudio-cli modes (docs/interfaces.md): the JSON contract, BO-105-like baseline frequencies,
// and exit code 2 with a one-line message naming the file and key for every kind of bad input.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "run_cli.hpp"
#include "support/test_rotors.hpp"

using nlohmann::json;
using rotorstudio::test::runCli;
namespace fs = std::filesystem;

namespace {

long lines(const std::string& s) {
  return std::count(s.begin(), s.end(), '\n');
}

// Writes the baseline rotor JSON with `edit` applied and returns the file's path.
std::string brokenRotor(const std::string& name, const std::function<void(json&)>& edit) {
  std::ifstream in(rotorstudio::test::sourcePath("resources/rotors/bo105-like.rotor.json"));
  json j = json::parse(in);
  edit(j);
  const auto dir = fs::temp_directory_path() / "rotorstudio-cli-modes";
  fs::create_directories(dir);
  const auto path = dir / name;
  std::ofstream(path) << j.dump();
  return path.string();
}

void expectBadInput(const std::string& args, const std::string& must_mention) {
  const auto r = runCli(args);
  EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(must_mention), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

}  // namespace

TEST(CliModes, BaselineIsBo105Like) {
  const auto r = runCli("modes --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_EQ(j["modes"].size(), 9u);  // the preset's analysis.modes
  std::map<std::string, std::vector<double>> by_kind;
  for (const auto& m : j["modes"]) {
    by_kind[m["kind"].get<std::string>()].push_back(m["frequency_per_rev"].get<double>());
    EXPECT_TRUE(m.contains("index"));
  }
  EXPECT_NEAR(by_kind["lag"].at(0), 0.70, 0.02);
  EXPECT_NEAR(by_kind["flap"].at(0), 1.13, 0.02);
  EXPECT_NEAR(by_kind["torsion"].at(0), 3.6, 0.1);
  EXPECT_TRUE(j["sweep"].empty());
}

TEST(CliModes, DesignAndOmegaRatioChangeTheFrequencies) {
  const auto base = json::parse(runCli("modes --json").out);
  const auto stiff = json::parse(runCli("modes --json --design 0.0108,0.0348,0.00615,1.0").out);
  EXPECT_GT(stiff["modes"][0]["frequency_per_rev"].get<double>(),
            base["modes"][0]["frequency_per_rev"].get<double>() + 0.05);
  const auto slow = json::parse(runCli("modes --json --omega-ratio 0.5").out);
  EXPECT_LT(slow["modes"][1]["frequency_per_rev"].get<double>(),
            base["modes"][1]["frequency_per_rev"].get<double>());
}

TEST(CliModes, SweepGivesOneRowPerSpeed) {
  const auto r = runCli("modes --json --sweep 0.2:1.2:0.25");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_EQ(j["sweep"].size(), 5u);
  EXPECT_DOUBLE_EQ(j["sweep"][0]["omega_ratio"].get<double>(), 0.2);
  EXPECT_EQ(j["sweep"][4]["frequencies_per_rev"].size(), 9u);
}

TEST(CliModes, HumanReadableTableWithoutJson) {
  const auto r = runCli("modes");
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("torsion"), std::string::npos);
}

TEST(CliModes, BadRotorFilesExitTwoNamingFileAndKey) {
  const auto missing = brokenRotor("missing.rotor.json", [](json& j) { j.erase("blades"); });
  expectBadInput("modes --rotor " + missing, "missing.rotor.json: blades: missing key");
  const auto type =
      brokenRotor("type.rotor.json", [](json& j) { j["sections"][0]["EIy"] = "stiff"; });
  expectBadInput("modes --rotor " + type, "sections[0].EIy: expected a number");
  const auto negative =
      brokenRotor("neg.rotor.json", [](json& j) { j["sections"][1]["mass"] = -1; });
  expectBadInput("modes --rotor " + negative, "sections[1].mass: must be positive");
  const auto order = brokenRotor("order.rotor.json", [](json& j) { j["sections"][1]["x"] = 0.5; });
  expectBadInput("modes --rotor " + order, "sections[1].x");
  const auto nan = brokenRotor("nan.rotor.json", [](json& j) { j["lock_number"] = "NaN"; });
  expectBadInput("modes --rotor " + nan, "lock_number");
  const auto enumv = brokenRotor("enum.rotor.json", [](json& j) { j["root"]["type"] = "teeter"; });
  expectBadInput("modes --rotor " + enumv, "root.type: unknown value \"teeter\"");
  expectBadInput("modes --rotor /nonexistent/none.rotor.json", "/nonexistent/none.rotor.json");
  const auto dir = fs::temp_directory_path() / "rotorstudio-cli-modes" / "truncated.rotor.json";
  std::ofstream(dir) << "{\"format\": \"rotorstudio.rotor/1\", \"name\": ";
  expectBadInput("modes --rotor " + dir.string(), "not valid JSON");
}

TEST(CliModes, BadFlagsExitTwo) {
  expectBadInput("modes --design 1,2,3", "--design");
  expectBadInput("modes --design 0.01,0.02,-0.006,1", "--design: GJ");
  expectBadInput("modes --omega-ratio -1", "--omega-ratio");
  expectBadInput("modes --omega-ratio nan", "--omega-ratio");
  expectBadInput("modes --sweep 1:0:0.1", "--sweep");
  expectBadInput("modes --sweep 0:1", "--sweep");
  expectBadInput("modes --sweep 0:1:0", "--sweep");
  expectBadInput("modes --frobnicate", "--frobnicate");
}

TEST(CliModes, AMisspelledKeyExitsTwoNamingTheNearestKey) {
  const auto typo =
      brokenRotor("typo.rotor.json", [](json& j) { j["analysis"]["structural_dampng"] = 0.01; });
  expectBadInput("modes --rotor " + typo, typo +
                                              ": analysis.structural_dampng: unknown key; did "
                                              "you mean 'structural_damping'?");
}

TEST(CliModes, AStiffnessBeyondAnyRotorsRangeExitsTwo) {
  const auto absurd =
      brokenRotor("absurd.rotor.json", [](json& j) { j["sections"][0]["EIy"] = 1e300; });
  expectBadInput("modes --rotor " + absurd, absurd + ": sections[0].EIy: must be at most 10000");
  expectBadInput("modes --design 1e300,0.0268,0.00615,1", "EIy");
}

// A binary file given as a rotor file: refused on one line of valid UTF-8 (the JSON parser's
// "last read" echoed its raw bytes).
TEST(CliModes, ABinaryRotorFileIsRefusedInPrintableText) {
  const auto path = fs::temp_directory_path() / "rotorstudio-cli-modes" / "binary.rotor.json";
  fs::create_directories(path.parent_path());
  {
    std::ofstream out(path, std::ios::binary);
    out << "\xff\xfe\x80\x01garbage\n\x1b[31m";
  }
  const auto r = runCli("modes --rotor " + path.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  for (const char c : r.err.substr(0, r.err.size() - 1)) {
    const auto byte = static_cast<unsigned char>(c);
    EXPECT_TRUE(byte >= 0x20 && byte < 0x7f)
        << "byte " << static_cast<int>(byte) << " in " << r.err;
  }
  EXPECT_NE(r.err.find("\\xFF"), std::string::npos) << r.err;
}
