// rotorstudio-cli report --csv (issue 35, item 10): a folder that cannot be made is refused with
// exit code 2 and its path, and only the named folder is ever created, not missing parents.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "run_cli.hpp"

using rotorstudio::test::runCli;
namespace fs = std::filesystem;

TEST(CliReport, CsvFolderIsCreatedAloneOrRefusedWithItsPath) {
  const fs::path dir = fs::temp_directory_path() / "rotorstudio-cli-report";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path db = dir / "s.rotorstudy";
  const auto made = runCli("optimize --case 2 --population 2 --generations 0 --db " + db.string());
  ASSERT_EQ(made.exit_code, 0) << made.err;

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
  fs::remove_all(dir);
}
