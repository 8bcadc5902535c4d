// The CLI contract of docs/interfaces.md: --help, --version, and exit code 2 with a one-line
// message for unknown flags and missing commands.
#include <gtest/gtest.h>

#include <algorithm>

#include "rotorstudio/version.hpp"
#include "run_cli.hpp"

using rotorstudio::test::runCli;

namespace {
long lines(const std::string& s) {
  return std::count(s.begin(), s.end(), '\n');
}
}  // namespace

TEST(CliBasics, HelpListsUsageAndExitsZero) {
  const auto r = runCli("--help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("rotorstudio-cli"), std::string::npos);
  EXPECT_NE(r.out.find("--version"), std::string::npos);
}

TEST(CliBasics, VersionPrintsTheEngineVersion) {
  const auto r = runCli("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out, std::string("rotorstudio-cli ") + rotorstudio::kVersion + "\n");
}

TEST(CliBasics, UnknownFlagExitsTwoWithOneLine) {
  const auto r = runCli("--no-such-flag");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("--no-such-flag"), std::string::npos) << r.err;
}

TEST(CliBasics, UnknownCommandExitsTwo) {
  const auto r = runCli("frobnicate");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
}

TEST(CliBasics, NoCommandExitsTwo) {
  const auto r = runCli("");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
}
