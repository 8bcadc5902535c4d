// rotorstudio-cli report --csv: a folder that cannot be made is refused with
// exit code 2 and its path, and only the named folder is ever created, not missing parents.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "run_cli.hpp"
#include "support/damaged_file.hpp"

using rotorstudio::test::runCli;
namespace fs = std::filesystem;

namespace {

// A fresh folder `name` of the temporary directory holding s.rotorstudy, a session of one case-II
// run of `population` and `generations` made by `optimize`; returns the session's path.
fs::path sessionInFreshFolder(const std::string& name, int population, int generations) {
  const fs::path dir = fs::temp_directory_path() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path db = dir / "s.rotorstudy";
  const auto made =
      runCli("optimize --case 2 --population " + std::to_string(population) + " --generations " +
             std::to_string(generations) + " --db " + db.string());
  EXPECT_EQ(made.exit_code, 0) << made.err;
  return db;
}

}  // namespace

TEST(CliReport, CsvFolderIsCreatedAloneOrRefusedWithItsPath) {
  const fs::path db = sessionInFreshFolder("rotorstudio-cli-report", 2, 0);
  const fs::path dir = db.parent_path();

  const fs::path deep = dir / "missing" / "csv";
  auto r = runCli("report --db " + db.string() + " --csv " + deep.string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(deep.string()), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "missing"));

  const fs::path file = dir / "a-file";
  std::ofstream(file) << "not a folder";
  r = runCli("report --db " + db.string() + " --csv " + (file / "csv").string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find((file / "csv").string()), std::string::npos) << r.err;

  r = runCli("report --db " + db.string() + " --csv " + (dir / "csv").string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "csv" / "runs.csv"));
  // With a trailing separator the folder is the same one (it was refused as its own parent).
  r = runCli("report --db " + db.string() + " --csv " + (dir / "slash").string() + "/");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "slash" / "runs.csv"));
  fs::remove_all(dir);
}

// A damaged session: one line naming the first problem and the count (it was a 101-line dump);
// --verbose lists every problem, one per line.
TEST(CliReport, ADamagedSessionIsOneLineUnlessVerbose) {
  const fs::path db = sessionInFreshFolder("rotorstudio-cli-report-damaged", 4, 1);
  rotorstudio::test::scrambleDataPages(db);
  const auto brief = runCli("report --db " + db.string());
  EXPECT_EQ(brief.exit_code, 2);
  EXPECT_EQ(std::count(brief.err.begin(), brief.err.end(), '\n'), 1) << brief.err;
  EXPECT_NE(brief.err.find("the database is damaged: "), std::string::npos) << brief.err;
  EXPECT_NE(brief.err.find("--verbose lists them"), std::string::npos) << brief.err;
  const auto verbose = runCli("report --db " + db.string() + " --verbose");
  EXPECT_EQ(verbose.exit_code, 2);
  EXPECT_GT(std::count(verbose.err.begin(), verbose.err.end(), '\n'), 2) << verbose.err;
  fs::remove_all(db.parent_path());
}
