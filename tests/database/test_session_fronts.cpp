// A pareto run's fronts in a study session: written with their generation, read back bit for bit
// in order, replaced when the generation is replayed, absent for other runs and generations, and
// a session created without the fronts table (an older schema) read-only without a front.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "rotorstudio/database/session.hpp"
#include "rotorstudio/database/session_schema.hpp"
#include "rotorstudio/database/statement.hpp"
#include "session_files.hpp"

namespace fs = std::filesystem;
using namespace rotorstudio;
using database::Session;

namespace {

study::StudySpec paretoStudy() {
  study::StudySpec s = test::presetStudy("pareto session");
  s.objective.kind = study::ObjectiveKind::Pareto;
  s.objective.pareto = {2, 4, 8};  // Fz, My, mass
  s.optimizer = optim::OptimizerKind::Nsga2;
  s.ga.population = 8;
  return s;
}

study::StudyProgress progress(int generation, std::size_t points) {
  study::StudyProgress p;
  p.generation = generation;
  p.best_objective = 0.7;
  p.mean_objective = 0.9;
  p.worst_objective = 1.2;
  p.best.design = {0.0108, 0.0268, 0.00615, 1.0};
  p.report.best_genome = {0.0108, 0.0268, 0.00615, 1.0};
  for (std::size_t i = 0; i < points; ++i) {
    const double t = static_cast<double>(i) + 0.1 * generation;
    p.front.push_back({{0.0108 + 1e-4 * t, 0.0268, 0.00615 * (1 + 1e-17 * t), 1.0 - 0.01 * t},
                       {0.7 + 0.1 * t, std::nextafter(0.9 - 0.1 * t, 0.0), 1.0 / 3.0 + t}});
  }
  return p;
}

}  // namespace

TEST(SessionFronts, RoundTripExactlyAndFollowAReplay) {
  const fs::path path = test::freshSessionPath("rotorstudio-session-fronts", "fronts.rotorstudy");
  {
    auto s = Session::create(path, paretoStudy());
    const long long run = s.beginRun(paretoStudy(), "0123456789abcdef");
    s.recordGeneration(run, progress(0, 3));
    s.recordGeneration(run, progress(1, 4));
    s.recordGeneration(run, progress(1, 2));  // a replay of generation 1 replaces its front
  }
  auto s = Session::open(path, true);
  EXPECT_EQ(s.front(1, 0), progress(0, 3).front);
  EXPECT_EQ(s.front(1, 1), progress(1, 2).front);
  EXPECT_TRUE(s.front(1, 2).empty());
  EXPECT_TRUE(s.front(2, 0).empty());
  const auto run = s.runStudy(1);
  EXPECT_EQ(run.objective.pareto, paretoStudy().objective.pareto);
  EXPECT_EQ(s.run(1).best_objective, 0.7);  // the first objective's best on the front
}

TEST(SessionFronts, ASessionWithoutTheTableHasNoFront) {
  const fs::path path = test::freshSessionPath("rotorstudio-session-fronts", "older.rotorstudy");
  {
    auto s = Session::create(path, test::presetStudy("older"));
    const long long run = s.beginRun(test::presetStudy("older"), "0123456789abcdef");
    s.recordGeneration(run, progress(0, 0));
    // As a session of the schema before the fronts table: the table dropped, the version back.
    s.connection().execute("DROP TABLE fronts");
    s.connection().execute("PRAGMA user_version=" + std::to_string(database::kSchemaVersion - 1));
  }
  auto s = Session::open(path, true);
  EXPECT_TRUE(s.front(1, 0).empty());
  EXPECT_EQ(s.generations(1).size(), 1u);
}
