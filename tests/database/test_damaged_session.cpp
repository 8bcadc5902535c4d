// A damaged session file is refused in one line: the first problem SQLite's
// check found and how many there are; DatabaseError::details() holds every one (what the CLI
// prints with --verbose), not a hundred-line message.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "rotorstudio/database/session.hpp"
#include "session_files.hpp"
#include "support/damaged_file.hpp"

namespace fs = std::filesystem;
using namespace rotorstudio;

namespace {

// A session of one run with 40 generations, its data pages scrambled.
fs::path damagedSession() {
  const auto path = test::freshSessionPath("rotorstudio-damaged-tests", "damaged.rotorstudy");
  const study::StudySpec s = test::presetStudy("damaged");
  {
    auto session = database::Session::create(path, s);
    const long long run = session.beginRun(s, "key");
    for (int g = 0; g < 40; ++g) {
      study::StudyProgress p;
      p.generation = g;
      p.best.design = {0.0108, 0.0268, 0.00615, 1.0};
      p.report.best_genome = {0.0108, 0.0268, 0.00615, 1.0};
      p.report.population.assign(20, {0.0108, 0.0268, 0.00615, 1.0});
      p.report.fitness.assign(20, 1.0);
      session.recordGeneration(run, p);
    }
  }
  test::scrambleDataPages(path);
  return path;
}

}  // namespace

TEST(DamagedSession, IsRefusedInOneLineWithTheCount) {
  const auto path = damagedSession();
  try {
    database::Session::open(path, true);
    ADD_FAILURE() << "a damaged file was opened";
  } catch (const database::DatabaseError& e) {
    const std::string message = e.what();
    EXPECT_EQ(std::count(message.begin(), message.end(), '\n'), 0) << message;
    EXPECT_NE(message.find(path.string() + ": the database is damaged: "), std::string::npos)
        << message;
    EXPECT_NE(message.find(" more problems)"), std::string::npos) << message;
    EXPECT_GT(e.details().size(), 2u);
    EXPECT_NE(message.find(e.details().front()), std::string::npos) << message;
  }
}
