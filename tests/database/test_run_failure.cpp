// A run that cannot go on is marked "failed" with its reason (issue 35, item 4), not left
// "running": here the observer of its first generation throws (as a full disk would), and the
// run's row says so.
#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "rotorstudio/database/session_run.hpp"
#include "rotorstudio/model/rotor_file.hpp"
#include "rotorstudio/study/study_spec.hpp"

namespace fs = std::filesystem;
using namespace rotorstudio;

TEST(RunFailure, ARunThatCannotGoOnIsMarkedFailedWithTheReason) {
  const auto dir = fs::temp_directory_path() / "rotorstudio-run-failure-tests";
  fs::create_directories(dir);
  const auto path = dir / "failed.rotorstudy";
  for (const char* suffix : {"", "-wal", "-shm"})
    fs::remove(path.string() + suffix);
  study::StudySpec s;
  s.name = "failing run";
  s.rotor = model::readRotorFile(std::string(ROTORSTUDIO_SOURCE_DIR) +
                                 "/resources/rotors/bo105-like.rotor.json");
  s.rotor.analysis.aerodynamics = model::Aerodynamics::QuasiSteady;
  s.variables = study::paperBounds(s.baseline());
  s.ga.population = 2;
  s.ga.generations = 1;
  auto session = database::Session::create(path, s);
  const study::StudyObserver full_disk = [](const study::StudyProgress&) {
    throw std::runtime_error("database or disk is full");
  };
  EXPECT_THROW(database::startRun(session, s, full_disk), std::runtime_error);
  const database::RunRecord run = session.runs().at(0);
  EXPECT_EQ(run.status, "failed");
  EXPECT_EQ(run.failure, "database or disk is full");
  EXPECT_FALSE(run.finished_at.empty());
}
