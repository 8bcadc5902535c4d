// A constrained run's constraint values in a study session: every candidate's written with its
// generation and read back exactly (an absent bound stays absent), replaced when the generation
// is replayed, none for a design the run did not evaluate, and none from a session written
// before the table existed (opened read-only, not upgraded).
#include <gtest/gtest.h>

#include "rotorstudio/database/session.hpp"
#include "rotorstudio/database/session_schema.hpp"
#include "session_files.hpp"

namespace fs = std::filesystem;
using namespace rotorstudio;
using database::Session;

namespace {

study::StudySpec constrainedStudy() {
  study::StudySpec s = test::presetStudy("constrained session");
  s.constraints.frequency_placement = study::FrequencyPlacementSpec{};
  s.constraints.blade_mass = study::FractionBoundsSpec{0.9, 1.1};
  return s;
}

const model::DesignVector kDesign{0.0108, 0.0268, 0.00615, 0.95};

study::StudyProgress progress(int generation, double margin) {
  study::StudyProgress p;
  p.generation = generation;
  p.best_objective = 0.8;
  p.best.design = kDesign;
  p.report.best_genome = {0.0108, 0.0268, 0.00615, 0.95};
  study::DesignResult r;
  r.design = kDesign;
  p.batch = {r};
  study::ConstraintReport report;
  report.values = {
      {study::kFrequencyPlacement, "/rev", 0.2 + margin, 0.2, std::nullopt, margin, 0.0,
       "torsion 1 at 3.750 /rev"},
      {study::kBladeMass, "of baseline", 0.95, 0.9, 1.1, 0.05, 0.0, "40.00 kg (baseline 42.1)"}};
  p.constraints = {report};
  return p;
}

}  // namespace

TEST(SessionConstraints, RoundTripExactlyAndFollowAReplay) {
  const fs::path path =
      test::freshSessionPath("rotorstudio-session-constraints", "constraints.rotorstudy");
  {
    auto s = Session::create(path, constrainedStudy());
    const long long run = s.beginRun(constrainedStudy(), "0123456789abcdef");
    s.recordGeneration(run, progress(0, 0.01));
    s.recordGeneration(run, progress(1, 1.0 / 3.0));  // the same design again: replaced
  }
  auto s = Session::open(path, true);
  EXPECT_EQ(s.constraintValues(1, kDesign), progress(1, 1.0 / 3.0).constraints[0].values);
  EXPECT_TRUE(s.constraintValues(1, {0.01, 0.02, 0.003, 1.0}).empty());
  EXPECT_TRUE(s.constraintValues(2, kDesign).empty());
  EXPECT_EQ(s.runStudy(1).constraints, constrainedStudy().constraints);
}

TEST(SessionConstraints, ASessionWithoutTheTableHasNoConstraintValues) {
  const fs::path path =
      test::freshSessionPath("rotorstudio-session-constraints", "older.rotorstudy");
  {
    auto s = Session::create(path, test::presetStudy("older"));
    const long long run = s.beginRun(test::presetStudy("older"), "0123456789abcdef");
    s.recordGeneration(run, progress(0, 0.01));
    // As a session of the schema before constraint values: the table dropped, the version back.
    s.connection().execute("DROP TABLE constraint_values");
    s.connection().execute("PRAGMA user_version=" + std::to_string(database::kSchemaVersion - 1));
  }
  auto s = Session::open(path, true);
  EXPECT_TRUE(s.constraintValues(1, kDesign).empty());
  EXPECT_EQ(s.generations(1).size(), 1u);
}
