#pragma once
// The schema of a study session database (`*.rotorstudy`, docs/interfaces.md; docs/architecture.md,
// "SQLite"). PRAGMA application_id marks the file as a RotorStudio session and
// PRAGMA user_version is its schema version; each migration step (version v -> v + 1) runs in its
// own transaction, so a file is always at a whole version.
//
// Version 1: study (the definition as written), runs (settings, seed, model key, status,
// timestamps, engine version, summary), generations (statistics and best individual),
// individuals (genes and fitness of every member of every generation), evaluations (the cache:
// design, model key, convergence, trim, steady and normalised hub loads, cost).
// Version 2: responses (azimuthal tip responses and hub loads of the designs a user looks at).
// Version 3: runs.failure (why a failed run could not go on) and runs.owner (the process writing
// a running run, run_owner.hpp). A version-2 file opens read-only as it is: readers take the two
// columns as empty.
// Version 4: sweep_points (the points of flight-condition sweeps, sweep_record.hpp). Readers of an
// older file find no sweep: they look for the table, not at the version.
// Version 5: fronts (a pareto run's non-dominated front of each generation: design and objective
// vector of every member, written with its generation). Readers of an older file find no front:
// they look for the table, not at the version.
// Version 6: constraint_values (a constrained run's design constraints of every candidate it
// evaluated: value, bounds, margin, violation; study/design_constraints.hpp). Readers of an older
// file find none: they look for the table, not at the version.
#include "rotorstudio/database/connection.hpp"

namespace rotorstudio::database {

inline constexpr long long kApplicationId = 0x524F5453;  // "ROTS"
inline constexpr int kSchemaVersion = 6;
// The oldest version a read-only connection reads without upgrading the file.
inline constexpr int kOldestReadOnlyVersion = 2;

// The file's schema version (0 for an empty database).
int schemaVersion(Connection& db);

// Brings the database from its version to `target` (<= kSchemaVersion) one step at a time, each
// step in its own transaction; an empty database becomes a session. Throws DatabaseError for a
// read-only connection that needs migrating.
void migrate(Connection& db, int target = kSchemaVersion);

// Refuses (DatabaseError naming the file) a database that is not a RotorStudio session (another
// application id, or tables but no id), is from a newer schema version, or fails
// PRAGMA quick_check (the message names the first problem and their count; details() lists
// them).
void checkSession(Connection& db);

}  // namespace rotorstudio::database
