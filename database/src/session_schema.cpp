#include "rotorstudio/database/session_schema.hpp"

#include <array>
#include <sstream>
#include <string>

#include "rotorstudio/database/statement.hpp"

namespace rotorstudio::database {

namespace {

// Step v creates version v + 1 from version v.
constexpr std::array<const char*, kSchemaVersion> kSteps = {
    R"sql(
CREATE TABLE study(
  id INTEGER PRIMARY KEY CHECK (id = 1),
  name TEXT NOT NULL,
  definition TEXT NOT NULL,
  created_at TEXT NOT NULL,
  engine_version TEXT NOT NULL);
CREATE TABLE runs(
  id INTEGER PRIMARY KEY,
  definition TEXT NOT NULL,
  seed INTEGER NOT NULL,
  model_key TEXT NOT NULL,
  status TEXT NOT NULL,
  started_at TEXT NOT NULL,
  finished_at TEXT,
  engine_version TEXT NOT NULL,
  baseline_objective REAL,
  best_objective REAL,
  best_design BLOB,
  evaluations INTEGER NOT NULL DEFAULT 0,
  computed INTEGER NOT NULL DEFAULT 0,
  wall_s REAL NOT NULL DEFAULT 0);
CREATE TABLE generations(
  run_id INTEGER NOT NULL REFERENCES runs(id) ON DELETE CASCADE,
  generation INTEGER NOT NULL,
  best REAL, mean REAL, worst REAL,
  failed INTEGER NOT NULL,
  evaluations INTEGER NOT NULL,
  computed INTEGER NOT NULL,
  stall INTEGER NOT NULL,
  wall_s REAL NOT NULL,
  best_genes BLOB NOT NULL,
  best_design BLOB NOT NULL,
  best_normalized BLOB NOT NULL,
  PRIMARY KEY (run_id, generation));
CREATE TABLE individuals(
  run_id INTEGER NOT NULL,
  generation INTEGER NOT NULL,
  idx INTEGER NOT NULL,
  genes BLOB NOT NULL,
  fitness REAL,
  PRIMARY KEY (run_id, generation, idx),
  FOREIGN KEY (run_id, generation) REFERENCES generations(run_id, generation) ON DELETE CASCADE);
CREATE TABLE evaluations(
  model_key TEXT NOT NULL,
  design BLOB NOT NULL,
  converged INTEGER NOT NULL,
  failure TEXT NOT NULL,
  normalized BLOB NOT NULL,
  steady BLOB NOT NULL,
  trim BLOB NOT NULL,
  trim_iterations INTEGER NOT NULL,
  response_solves INTEGER NOT NULL,
  wall_ms REAL NOT NULL,
  PRIMARY KEY (model_key, design));
)sql",
    R"sql(
CREATE TABLE responses(
  id INTEGER PRIMARY KEY,
  run_id INTEGER REFERENCES runs(id) ON DELETE CASCADE,
  label TEXT NOT NULL,
  model_key TEXT NOT NULL,
  design BLOB NOT NULL,
  psi BLOB NOT NULL,
  tip_flap BLOB NOT NULL,
  tip_lag BLOB NOT NULL,
  tip_torsion BLOB NOT NULL,
  hub_loads BLOB NOT NULL,
  UNIQUE (run_id, label));
)sql",
    R"sql(
ALTER TABLE runs ADD COLUMN failure TEXT;
ALTER TABLE runs ADD COLUMN owner TEXT;
)sql",
    // Flight-condition sweeps (study/flight_sweep.hpp): one row per point of one design's curve
    // of one sweep; the sweep's and the curve's columns repeat on each of their points.
    R"sql(
CREATE TABLE sweep_points(
  sweep INTEGER NOT NULL,
  curve INTEGER NOT NULL,
  idx INTEGER NOT NULL,
  parameter TEXT NOT NULL,
  model TEXT NOT NULL,
  created_at TEXT NOT NULL,
  label TEXT NOT NULL,
  design BLOB NOT NULL,
  value REAL NOT NULL,
  converged INTEGER NOT NULL,
  warm_started INTEGER NOT NULL,
  failure TEXT NOT NULL,
  amplitude BLOB NOT NULL,
  normalized BLOB NOT NULL,
  wall_ms REAL NOT NULL,
  PRIMARY KEY (sweep, curve, idx));
)sql",
    // A pareto run's non-dominated front of each generation (session.hpp: fronts()).
    R"sql(
CREATE TABLE fronts(
  run_id INTEGER NOT NULL,
  generation INTEGER NOT NULL,
  idx INTEGER NOT NULL,
  design BLOB NOT NULL,
  objectives BLOB NOT NULL,
  PRIMARY KEY (run_id, generation, idx),
  FOREIGN KEY (run_id, generation) REFERENCES generations(run_id, generation) ON DELETE CASCADE);
)sql",
    // A constrained run's constraints of each candidate (session.hpp: constraintValues()).
    R"sql(
CREATE TABLE constraint_values(
  run_id INTEGER NOT NULL REFERENCES runs(id) ON DELETE CASCADE,
  design BLOB NOT NULL,
  name TEXT NOT NULL,
  unit TEXT NOT NULL,
  value REAL NOT NULL,
  lower REAL,
  upper REAL,
  margin REAL NOT NULL,
  violation REAL NOT NULL,
  detail TEXT NOT NULL,
  PRIMARY KEY (run_id, design, name));
)sql"};

}  // namespace

int schemaVersion(Connection& db) {
  return static_cast<int>(db.queryInteger("PRAGMA user_version"));
}

void migrate(Connection& db, int target) {
  for (int v = schemaVersion(db); v < target; ++v) {
    if (db.readOnly())
      throw DatabaseError(db.path().string() + ": schema version " + std::to_string(v) +
                          " needs an upgrade, but the file is open read-only");
    Transaction t(db);
    if (v == 0)
      db.execute("PRAGMA application_id=" + std::to_string(kApplicationId));
    db.execute(kSteps[static_cast<std::size_t>(v)]);
    db.execute("PRAGMA user_version=" + std::to_string(v + 1));
    t.commit();
  }
}

void checkSession(Connection& db) {
  const std::string file = db.path().string();
  const long long id = db.queryInteger("PRAGMA application_id");
  const long long tables = db.queryInteger("SELECT count(*) FROM sqlite_schema");
  if (id != kApplicationId && (id != 0 || tables > 0))
    throw DatabaseError(file + ": not a RotorStudio study session (another application's file)");
  const int version = schemaVersion(db);
  if (version > kSchemaVersion)
    throw DatabaseError(file + ": written by a newer RotorStudio (schema version " +
                        std::to_string(version) + ", this version reads up to " +
                        std::to_string(kSchemaVersion) + ")");
  // quick_check gives "ok", or up to 100 problems, in rows of one or more lines each.
  std::vector<std::string> problems;
  {
    Statement check(db, "PRAGMA quick_check");
    while (check.step()) {
      std::istringstream lines(check.text(0));
      for (std::string line; std::getline(lines, line);) {
        if (!line.empty() && line != "ok" && !line.starts_with("*** in database"))
          problems.push_back(line);
      }
    }
  }
  if (!problems.empty()) {
    const std::string more =
        problems.size() > 1 ? " (and " + std::to_string(problems.size() - 1) + " more problems)"
                            : "";
    throw DatabaseError(file + ": the database is damaged: " + problems.front() + more, problems);
  }
}

}  // namespace rotorstudio::database
