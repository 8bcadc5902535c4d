// Flight-condition sweeps in a study session (table sweep_points): every curve and point read
// back exactly as stored, in order, failed points with their reason; a read-only session refuses
// to store one; a file written before sweeps were stored has none, read-only as it is, and gains
// the table when opened read-write.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "rotorstudio/database/session.hpp"
#include "rotorstudio/database/session_schema.hpp"
#include "session_files.hpp"

namespace fs = std::filesystem;
using namespace rotorstudio;
using database::DatabaseError;
using database::Session;
using database::SweepCurveRecord;
using database::SweepPointRecord;
using database::SweepRecord;

namespace {

fs::path tempPath(const std::string& name) {
  return test::freshSessionPath("rotorstudio-sweep-tests", name);
}

SweepPointRecord point(double value, double scale, bool converged) {
  SweepPointRecord p;
  p.value = value;
  p.converged = converged;
  p.warm_started = converged && value > 0.1;
  p.failure = converged ? "" : "the trim did not converge: \"residual\" 1e-3";
  if (converged) {
    p.amplitude = {1e-3 * scale, 2e-3, std::nextafter(3e-3, 1.0), 4e-4, 5e-4 * scale, 6e-5};
    p.normalized = {0.1 * scale, 0.2, 0.3, 0.4, 0.5, 1.0 / 3.0};
  }
  p.wall_ms = 12.5 * scale;
  return p;
}

SweepRecord twoCurves() {
  SweepRecord s;
  s.parameter = study::SweepParameter::CtOverSigma;
  s.model = "Linear (Drees) inflow, quasi-steady aerodynamics";
  s.curves.push_back({"baseline",
                      {0.0108, 0.0268, 0.00615, 1.0},
                      {point(0.06, 1.0, true), point(0.08, 1.1, true), point(0.1, 1.2, false)}});
  s.curves.push_back({"best of run 1",
                      {0.0113, 0.03, 0.006, 1.0 + 1e-15},
                      {point(0.06, 0.9, true), point(0.08, 0.8, true), point(0.1, 0.7, true)}});
  return s;
}

void expectSame(const SweepRecord& expected, const SweepRecord& got) {
  EXPECT_EQ(got.parameter, expected.parameter);
  EXPECT_EQ(got.model, expected.model);
  EXPECT_FALSE(got.created_at.empty());
  ASSERT_EQ(got.curves.size(), expected.curves.size());
  for (std::size_t c = 0; c < expected.curves.size(); ++c) {
    const SweepCurveRecord& e = expected.curves[c];
    const SweepCurveRecord& g = got.curves[c];
    EXPECT_EQ(g.label, e.label);
    EXPECT_TRUE(g.design == e.design) << e.label;
    ASSERT_EQ(g.points.size(), e.points.size());
    for (std::size_t k = 0; k < e.points.size(); ++k) {
      EXPECT_EQ(g.points[k].value, e.points[k].value);
      EXPECT_EQ(g.points[k].converged, e.points[k].converged);
      EXPECT_EQ(g.points[k].warm_started, e.points[k].warm_started);
      EXPECT_EQ(g.points[k].failure, e.points[k].failure);
      EXPECT_EQ(g.points[k].amplitude, e.points[k].amplitude);  // bit for bit
      EXPECT_EQ(g.points[k].normalized, e.points[k].normalized);
      EXPECT_EQ(g.points[k].wall_ms, e.points[k].wall_ms);
    }
  }
}

Session newSession(const fs::path& path) {
  return Session::create(path, test::presetStudy("sweep test"));
}

}  // namespace

TEST(SessionSweeps, ASweepReadsBackAsStored) {
  const auto path = tempPath("sweeps.rotorstudy");
  const SweepRecord first = twoCurves();
  SweepRecord second = twoCurves();
  second.parameter = study::SweepParameter::AdvanceRatio;
  second.curves.pop_back();
  {
    Session s = newSession(path);
    EXPECT_TRUE(s.sweeps().empty());
    EXPECT_EQ(s.storeSweep(first), 1);
    EXPECT_EQ(s.storeSweep(second), 2);
  }
  Session reader = Session::open(path, true);
  const std::vector<SweepRecord> stored = reader.sweeps();
  ASSERT_EQ(stored.size(), 2u);
  EXPECT_EQ(stored[0].id, 1);
  EXPECT_EQ(stored[1].id, 2);
  expectSame(first, stored[0]);
  expectSame(second, stored[1]);
  EXPECT_THROW(reader.storeSweep(first), DatabaseError);
  EXPECT_EQ(reader.sweeps().size(), 2u);
}

// A session of the version before sweep_points (its table dropped, the version set back) opens
// read-only with no sweeps, and read-write gains the table.
TEST(SessionSweeps, AnOlderSessionHasNoneUntilUpgraded) {
  const auto path = tempPath("older.rotorstudy");
  {
    Session s = newSession(path);
    // Version 3: before sweep_points (step 4), fronts (step 5) and constraint_values (step 6).
    s.connection().execute("DROP TABLE constraint_values");
    s.connection().execute("DROP TABLE fronts");
    s.connection().execute("DROP TABLE sweep_points");
    s.connection().execute("PRAGMA user_version=3");
  }
  {
    Session old = Session::open(path, true);
    EXPECT_TRUE(old.sweeps().empty());
  }
  Session upgraded = Session::open(path);
  EXPECT_EQ(database::schemaVersion(upgraded.connection()), database::kSchemaVersion);
  EXPECT_EQ(upgraded.storeSweep(twoCurves()), 1);
  ASSERT_EQ(upgraded.sweeps().size(), 1u);
  expectSame(twoCurves(), upgraded.sweeps().front());
}

// The stored form of an engine point: the amplitudes of a converged point, none of a failed one.
TEST(SessionSweeps, AnEnginePointsRecord) {
  study::SweepPoint p;
  p.value = 0.25;
  p.warm_started = true;
  p.evaluation.converged = true;
  p.evaluation.vibratory.amplitude = {1, 2, 3, 4, 5, 6};
  p.evaluation.vibratory.normalized = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6};
  p.evaluation.wall_ms = 40.0;
  const SweepPointRecord r = database::sweepPointRecord(p);
  EXPECT_EQ(r.value, 0.25);
  EXPECT_TRUE(r.converged && r.warm_started);
  EXPECT_EQ(r.amplitude, p.evaluation.vibratory.amplitude);
  EXPECT_EQ(r.normalized, p.evaluation.vibratory.normalized);
  EXPECT_EQ(r.wall_ms, 40.0);
  p.evaluation.converged = false;
  p.evaluation.failure = "diverged";
  const SweepPointRecord failed = database::sweepPointRecord(p);
  EXPECT_FALSE(failed.converged);
  EXPECT_EQ(failed.failure, "diverged");
  EXPECT_EQ(failed.amplitude, loads::LoadVector{});
}
