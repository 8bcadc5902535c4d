// A run that cannot go on is marked "failed" with its reason, not left
// "running": here the observer of its first generation throws (as a full disk would), and the
// run's row says so.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "rotorstudio/database/session.hpp"
#include "rotorstudio/study/study_service.hpp"
#include "session_files.hpp"

using namespace rotorstudio;

TEST(RunFailure, ARunThatCannotGoOnIsMarkedFailedWithTheReason) {
  const auto path = test::freshSessionPath("rotorstudio-run-failure-tests", "failed.rotorstudy");
  study::StudySpec s = test::presetStudy("failing run");
  s.rotor.analysis.aerodynamics = model::Aerodynamics::QuasiSteady;
  s.ga.population = 2;
  auto session = database::Session::create(path, s);
  const study::StudyObserver full_disk = [](const study::StudyProgress&) {
    throw std::runtime_error("database or disk is full");
  };
  EXPECT_THROW(study::StudyService(session).start(s, study::RunCallbacks(full_disk)),
               std::runtime_error);
  const database::RunRecord run = session.runs().at(0);
  EXPECT_EQ(run.status, "failed");
  EXPECT_EQ(run.failure, "database or disk is full");
  EXPECT_FALSE(run.finished_at.empty());
}
