#include "rotorstudio/database/session.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sqlite3.h>
#include <unistd.h>
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <functional>
#include <limits>

#include "rotorstudio/database/run_owner.hpp"
#include "rotorstudio/database/session_schema.hpp"
#include "rotorstudio/database/statement.hpp"
#include "rotorstudio/input_error.hpp"
#include "rotorstudio/study/study_file.hpp"
#include "rotorstudio/version.hpp"

namespace rotorstudio::database {

namespace {

namespace fs = std::filesystem;

// How a constraint's absent bound is stored (NULL: Statement::bind of a non-finite value).
constexpr double kNoBound = std::numeric_limits<double>::infinity();

std::string now() {
  const std::time_t t = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&t, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

std::vector<double> designValues(const model::DesignVector& x) {
  const auto a = x.asArray();
  return {a.begin(), a.end()};
}

std::vector<double> loadValues(const loads::LoadVector& v) {
  return {v.begin(), v.end()};
}

loads::LoadVector toLoads(const std::vector<double>& v, const fs::path& file) {
  if (v.size() != 6)
    throw DatabaseError(file.string() + ": a stored load vector does not have six values");
  loads::LoadVector out{};
  std::copy(v.begin(), v.end(), out.begin());
  return out;
}

model::DesignVector toDesign(const std::vector<double>& v, const fs::path& file) {
  if (v.size() != 4)
    throw DatabaseError(file.string() + ": a stored design does not have four values");
  return model::DesignVector::fromArray({v[0], v[1], v[2], v[3]});
}

std::vector<double> trimVector(const aeroelastic::TrimSummary& t) {
  const auto v = study::trimValues(t);
  return {v.begin(), v.end()};
}

aeroelastic::TrimSummary toTrim(const std::vector<double>& v, const fs::path& file) {
  if (v.size() != study::kTrimValues)
    throw DatabaseError(file.string() + ": a stored trim does not have sixteen values");
  std::array<double, study::kTrimValues> a{};
  std::copy(v.begin(), v.end(), a.begin());
  return study::trimFromValues(a);
}

// A study definition as the session stores it (writeStudy: the rotor inline).
study::StudySpec parseStored(const std::string& text, const std::string& source) {
  return study::parseStudy(text, source, [&source](const std::string&) -> study::RotorText {
    throw DatabaseError(source + ": the stored study has no inline rotor");
  });
}

// Removes what a process killed while creating `path` left beside it: `<path>.<pid>.partial` and
// its -wal, -shm and -journal files, for each pid that no process of this host has.
void removeStalePartials(const fs::path& path) {
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  const std::string prefix = path.filename().string() + ".";
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(dir, error)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(prefix, 0) != 0)
      continue;
    const std::size_t end = name.find(".partial", prefix.size());
    if (end == std::string::npos || end == prefix.size())
      continue;
    const std::string pid = name.substr(prefix.size(), end - prefix.size());
    if (pid.find_first_not_of("0123456789") != std::string::npos)
      continue;
    if (::kill(static_cast<pid_t>(std::stoll(pid)), 0) == 0 || errno != ESRCH)
      continue;  // its process still runs (or cannot be told): not stale
    std::error_code ignored;
    fs::remove(entry.path(), ignored);
  }
}

// Renames `from` to `to` unless `to` exists (never written over); false with errno set if not.
// Falls back to a checked rename on file systems without RENAME_NOREPLACE.
bool moveIntoPlace(const fs::path& from, const fs::path& to) {
  if (::renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), RENAME_NOREPLACE) == 0)
    return true;
  if (errno != EINVAL && errno != ENOSYS)
    return false;
  if (fs::exists(to)) {
    errno = EEXIST;
    return false;
  }
  return ::rename(from.c_str(), to.c_str()) == 0;
}

// Creates the SQLite file `path` whole: `fill` writes it as `<path>.<pid>.partial`, whose
// connection is closed (its -wal copied in and removed) before the file is renamed to `path`.
// A process killed on the way leaves no file at `path`; the next creation of `path` removes
// what it left. Throws DatabaseError if `path` exists or anything fails (nothing is left then).
void createWhole(const fs::path& path, const std::function<void(Connection&)>& fill) {
  removeStalePartials(path);
  const fs::path partial = path.string() + "." + std::to_string(::getpid()) + ".partial";
  std::error_code ignored;
  try {
    Connection db(partial, Connection::Mode::Create);
    fill(db);
  } catch (...) {
    for (const char* suffix : {"", "-wal", "-shm"})
      fs::remove(partial.string() + suffix, ignored);
    throw;
  }
  if (!moveIntoPlace(partial, path)) {
    const int error = errno;
    fs::remove(partial, ignored);
    throw DatabaseError(path.string() + ": cannot create: " + std::strerror(error));
  }
}

const char* statusName(optim::GaStatus s) {
  return optim::toString(s);
}

// Removes, unless dismissed, the `-wal` and `-shm` files of `path` that were not there when it
// was made: SQLite creates them beside a WAL-mode file opened only to be refused. Declared
// before the connections it outlives.
class SidecarCleanup {
 public:
  explicit SidecarCleanup(const fs::path& path) {
    for (std::size_t i = 0; i < kSuffixes.size(); ++i) {
      files_[i] = path.string() + kSuffixes[i];
      existed_[i] = fs::exists(files_[i]);
    }
  }
  ~SidecarCleanup() {
    if (dismissed_)
      return;
    std::error_code ignored;
    for (std::size_t i = 0; i < kSuffixes.size(); ++i) {
      if (!existed_[i])
        fs::remove(files_[i], ignored);
    }
  }
  SidecarCleanup(const SidecarCleanup&) = delete;
  SidecarCleanup& operator=(const SidecarCleanup&) = delete;
  void dismiss() { dismissed_ = true; }

 private:
  static constexpr std::array<const char*, 2> kSuffixes = {"-wal", "-shm"};
  std::array<std::string, 2> files_;
  std::array<bool, 2> existed_{};
  bool dismissed_ = false;
};

}  // namespace

Session::Session(Connection db, int schema) : db_(std::move(db)), schema_(schema) {
  const auto hasTable = [this](const std::string& name) {
    return db_.queryInteger("SELECT count(*) FROM sqlite_schema WHERE type = 'table' AND name = '" +
                            name + "'") > 0;
  };
  has_fronts_ = hasTable("fronts");
  has_constraints_ = hasTable("constraint_values");
}

Session Session::create(const fs::path& path, const study::StudySpec& spec) {
  if (fs::exists(path))
    throw DatabaseError(path.string() +
                        ": already exists (a new session is never written over "
                        "a file; open it to add runs)");
  createWhole(path, [&spec](Connection& db) {
    migrate(db);
    Statement(db,
              "INSERT INTO study(id, name, definition, created_at, engine_version) "
              "VALUES (1, ?, ?, ?, ?)")
        .bind(1, spec.name)
        .bind(2, study::writeStudy(spec))
        .bind(3, now())
        .bind(4, std::string(kVersion))
        .run();
  });
  Connection db(path, Connection::Mode::ReadWrite);
  const int schema = schemaVersion(db);
  return Session(std::move(db), schema);
}

Session Session::open(const fs::path& path, bool read_only) {
  if (!fs::exists(path))
    throw DatabaseError(path.string() + ": no such file");
  if (!fs::is_regular_file(path))
    throw DatabaseError(path.string() + ": not a file");
  SidecarCleanup cleanup(path);
  const bool writable = ::access(path.c_str(), W_OK) == 0;
  read_only = read_only || !writable;
  // Checked through a read-only connection first: a read-write one switches the file to WAL,
  // which must not happen to a file that is refused.
  {
    Connection probe(path, Connection::Mode::ReadOnly);
    checkSession(probe);
    const int version = schemaVersion(probe);
    if (version == 0)
      throw DatabaseError(path.string() + ": an empty database, not a study session");
    if (read_only && version < kOldestReadOnlyVersion)
      throw DatabaseError(path.string() + ": an older session (schema version " +
                          std::to_string(version) +
                          ") that must be upgraded, but the file is read-only");
  }
  Connection db(path, read_only ? Connection::Mode::ReadOnly : Connection::Mode::ReadWrite);
  if (!db.readOnly())
    migrate(db);
  if (db.queryInteger("SELECT count(*) FROM study") != 1)
    throw DatabaseError(path.string() + ": the session has no study definition");
  const int schema = schemaVersion(db);
  Session session(std::move(db), schema);
  if (!session.readOnly())
    session.markInterrupted();
  cleanup.dismiss();
  return session;
}

study::StudySpec Session::study() {
  Statement q(db_, "SELECT definition FROM study WHERE id = 1");
  if (!q.step())
    throw DatabaseError(path().string() + ": the session has no study definition");
  return parseStored(q.text(0), path().string() + " (study)");
}

long long Session::beginRun(const study::StudySpec& run_study, const std::string& model_key) {
  Statement(db_,
            "INSERT INTO runs(definition, seed, model_key, status, started_at, engine_version, "
            "owner) VALUES (?, ?, ?, 'running', ?, ?, ?)")
      .bind(1, study::writeStudy(run_study))
      .bind(2, static_cast<long long>(run_study.ga.seed))
      .bind(3, model_key)
      .bind(4, now())
      .bind(5, std::string(kVersion))
      .bind(6, RunOwner::self().text())
      .run();
  return db_.queryInteger("SELECT last_insert_rowid()");
}

void Session::takeOverRun(long long id, const study::StudySpec& run_study) {
  const RunRecord r = run(id);
  if (r.status == "running") {
    const std::optional<RunOwner> owner = RunOwner::parse(r.owner);
    throw DatabaseError(path().string() + ": run " + std::to_string(id) + " is being written by " +
                        (owner ? "process " + std::to_string(owner->pid) + " on " + owner->host
                               : std::string("another process")) +
                        "; it can be resumed once that process ends");
  }
  Statement(db_,
            "UPDATE runs SET status = 'running', owner = ?, failure = NULL, definition = ? "
            "WHERE id = ?")
      .bind(1, RunOwner::self().text())
      .bind(2, study::writeStudy(run_study))
      .bind(3, id)
      .run();
}

study::RecordedRun Session::recordedRun(long long id) {
  const RunRecord r = run(id);
  return {r.model_key, r.computed, r.wall_s};
}

void Session::storeEvaluation(const std::string& model_key, const study::DesignResult& r) {
  Statement(db_,
            "INSERT OR IGNORE INTO evaluations(model_key, design, converged, failure, normalized, "
            "steady, trim, trim_iterations, response_solves, wall_ms) "
            "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)")
      .bind(1, model_key)
      .bindBlob(2, designValues(r.design))
      .bind(3, static_cast<long long>(r.converged))
      .bind(4, r.failure)
      .bindBlob(5, loadValues(r.normalized))
      .bindBlob(6, loadValues(r.steady))
      .bindBlob(7, trimVector(r.trim))
      .bind(8, static_cast<long long>(r.trim_iterations))
      .bind(9, static_cast<long long>(r.response_solves))
      .bind(10, r.wall_ms)
      .run();
}

void Session::recordGeneration(long long run, const study::StudyProgress& p) {
  Statement key(db_, "SELECT model_key FROM runs WHERE id = ?");
  key.bind(1, run);
  if (!key.step())
    throw DatabaseError(path().string() + ": no run " + std::to_string(run));
  const std::string model_key = key.text(0);
  Transaction t(db_);
  Statement(db_, "DELETE FROM generations WHERE run_id = ? AND generation = ?")
      .bind(1, run)
      .bind(2, static_cast<long long>(p.generation))
      .run();
  Statement(db_,
            "INSERT INTO generations(run_id, generation, best, mean, worst, failed, evaluations, "
            "computed, stall, wall_s, best_genes, best_design, best_normalized) "
            "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)")
      .bind(1, run)
      .bind(2, static_cast<long long>(p.generation))
      .bind(3, p.best_objective)
      .bind(4, p.mean_objective)
      .bind(5, p.worst_objective)
      .bind(6, static_cast<long long>(p.failed))
      .bind(7, static_cast<long long>(p.evaluations))
      .bind(8, static_cast<long long>(p.computed))
      .bind(9, static_cast<long long>(p.report.generations_without_improvement))
      .bind(10, p.wall_s)
      .bindBlob(11, p.report.best_genome)
      .bindBlob(12, designValues(p.best.design))
      .bindBlob(13, loadValues(p.best.normalized))
      .run();
  Statement individual(db_,
                       "INSERT INTO individuals(run_id, generation, idx, genes, fitness) "
                       "VALUES (?, ?, ?, ?, ?)");
  for (std::size_t i = 0; i < p.report.population.size(); ++i) {
    individual.bind(1, run)
        .bind(2, static_cast<long long>(p.generation))
        .bind(3, static_cast<long long>(i))
        .bindBlob(4, p.report.population[i])
        .bind(5, p.report.fitness[i])
        .run();
  }
  if (!p.front.empty()) {
    if (!has_fronts_)
      throw DatabaseError(path().string() + ": the session has no table for a pareto run's front");
    Statement point(db_,
                    "INSERT INTO fronts(run_id, generation, idx, design, objectives) "
                    "VALUES (?, ?, ?, ?, ?)");
    for (std::size_t i = 0; i < p.front.size(); ++i) {
      point.bind(1, run)
          .bind(2, static_cast<long long>(p.generation))
          .bind(3, static_cast<long long>(i))
          .bindBlob(4, designValues(p.front[i].design))
          .bindBlob(5, p.front[i].objectives)
          .run();
    }
  }
  for (const auto& r : p.batch)
    storeEvaluation(model_key, r);
  for (const auto& c : p.condition_results)
    storeEvaluation(c.model_key, c.result);
  if (!p.constraints.empty()) {
    if (!has_constraints_)
      throw DatabaseError(path().string() + ": the session has no table for constraint values");
    Statement value(
        db_,
        "INSERT OR REPLACE INTO constraint_values(run_id, design, name, unit, value, "
        "lower, upper, margin, violation, detail) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
    for (std::size_t i = 0; i < p.constraints.size() && i < p.batch.size(); ++i) {
      for (const study::ConstraintValue& c : p.constraints[i].values) {
        value.bind(1, run)
            .bindBlob(2, designValues(p.batch[i].design))
            .bind(3, c.name)
            .bind(4, c.unit)
            .bind(5, c.value)
            .bind(6, c.lower.value_or(kNoBound))
            .bind(7, c.upper.value_or(kNoBound))
            .bind(8, c.margin)
            .bind(9, c.violation)
            .bind(10, c.detail)
            .run();
      }
    }
  }
  Statement(db_,
            "UPDATE runs SET evaluations = ?, computed = ?, wall_s = ?, best_objective = ?, "
            "best_design = ? WHERE id = ?")
      .bind(1, static_cast<long long>(p.evaluations))
      .bind(2, static_cast<long long>(p.computed))
      .bind(3, p.wall_s)
      .bind(4, p.best_objective)
      .bindBlob(5, designValues(p.best.design))
      .bind(6, run)
      .run();
  t.commit();
}

void Session::finishRun(long long run, const study::StudyResult& r) {
  Statement(db_,
            "UPDATE runs SET baseline_objective = ?, best_objective = ?, best_design = ?, "
            "evaluations = ?, computed = ?, wall_s = ? WHERE id = ?")
      .bind(1, r.baseline_objective)
      .bind(2, r.best_objective)
      .bindBlob(3, designValues(r.best.design))
      .bind(4, static_cast<long long>(r.ga.evaluations))
      .bind(5, static_cast<long long>(r.computed))
      .bind(6, r.wall_s)
      .bind(7, run)
      .run();
  endRun(run, statusName(r.ga.status), "");
}

void Session::failRun(long long run, const std::string& reason) {
  endRun(run, "failed", reason);
}

void Session::endRun(long long run, const std::string& status, const std::string& failure) {
  Statement q(db_,
              "UPDATE runs SET status = ?, failure = ?, finished_at = ?, owner = NULL "
              "WHERE id = ?");
  q.bind(1, status);
  if (failure.empty())
    q.bindNull(2);
  else
    q.bind(2, failure);
  q.bind(3, now()).bind(4, run).run();
  db_.checkpoint();
}

int Session::markInterrupted() {
  std::vector<long long> gone;
  {
    Statement q(db_, "SELECT id, coalesce(owner, '') FROM runs WHERE status = 'running'");
    while (q.step()) {
      if (runningRunLiveness(q.text(1)) == Liveness::Gone)
        gone.push_back(q.integer(0));
    }
  }
  for (const long long id : gone) {
    Statement(db_, "UPDATE runs SET status = 'interrupted', owner = NULL WHERE id = ?")
        .bind(1, id)
        .run();
  }
  if (!gone.empty())
    db_.checkpoint();
  return static_cast<int>(gone.size());
}

void Session::backupTo(const fs::path& target) {
  if (fs::exists(target))
    throw DatabaseError(target.string() + ": already exists (Save As never writes over a file)");
  createWhole(target, [this, &target](Connection& copy) {
    sqlite3_backup* backup = sqlite3_backup_init(copy.handle(), "main", db_.handle(), "main");
    if (!backup)
      throw DatabaseError(target.string() +
                          ": cannot start the copy: " + sqlite3_errmsg(copy.handle()));
    const int stepped = sqlite3_backup_step(backup, -1);  // every page in one step
    sqlite3_backup_finish(backup);
    if (stepped != SQLITE_DONE)
      throw DatabaseError(target.string() + ": the copy failed: " + sqlite3_errstr(stepped));
  });
}

std::vector<RunRecord> Session::runs() {
  std::vector<RunRecord> out;
  Statement q(db_, "SELECT id FROM runs ORDER BY id");
  while (q.step())
    out.push_back(run(q.integer(0)));
  return out;
}

RunRecord Session::run(long long id) {
  Statement q(
      db_,
      "SELECT id, status, seed, model_key, baseline_objective, best_objective, "
      "best_design, evaluations, computed, wall_s, started_at, "
      "coalesce(finished_at, ''), engine_version, definition, "
      "(SELECT coalesce(max(generation), -1) FROM generations WHERE run_id = runs.id), " +
          std::string(schema_ >= 3 ? "coalesce(failure, ''), coalesce(owner, '') " : "'', '' ") +
          "FROM runs WHERE id = ?");
  q.bind(1, id);
  if (!q.step())
    throw DatabaseError(path().string() + ": no run " + std::to_string(id));
  RunRecord r;
  r.id = q.integer(0);
  r.status = q.text(1);
  r.seed = static_cast<std::uint64_t>(q.integer(2));
  r.model_key = q.text(3);
  r.baseline_objective = q.real(4);
  r.best_objective = q.real(5);
  r.best_design = q.blob(6);
  r.evaluations = q.integer(7);
  r.computed = q.integer(8);
  r.wall_s = q.real(9);
  r.started_at = q.text(10);
  r.finished_at = q.text(11);
  r.engine_version = q.text(12);
  const study::StudySpec s =
      parseStored(q.text(13), path().string() + " (run " + std::to_string(id) + ")");
  r.population = s.ga.population;
  r.generations = s.ga.generations;
  r.last_generation = static_cast<int>(q.integer(14));
  r.failure = q.text(15);
  r.owner = q.text(16);
  if (r.status == "running" && runningRunLiveness(r.owner) == Liveness::Gone) {
    r.status = "interrupted";
    r.owner.clear();
  }
  return r;
}

study::StudySpec Session::runStudy(long long id) {
  Statement q(db_, "SELECT definition FROM runs WHERE id = ?");
  q.bind(1, id);
  if (!q.step())
    throw DatabaseError(path().string() + ": no run " + std::to_string(id));
  return parseStored(q.text(0), path().string() + " (run " + std::to_string(id) + ")");
}

std::vector<GenerationRecord> Session::generations(long long run, bool with_population) {
  std::vector<GenerationRecord> out;
  Statement q(db_,
              "SELECT generation, best, mean, worst, failed, evaluations, computed, stall, "
              "wall_s, best_genes, best_design, best_normalized FROM generations "
              "WHERE run_id = ? ORDER BY generation");
  q.bind(1, run);
  while (q.step()) {
    GenerationRecord g;
    g.generation = static_cast<int>(q.integer(0));
    g.best = q.real(1);
    g.mean = q.real(2);
    g.worst = q.real(3);
    g.failed = static_cast<int>(q.integer(4));
    g.evaluations = q.integer(5);
    g.computed = q.integer(6);
    g.stall = static_cast<int>(q.integer(7));
    g.wall_s = q.real(8);
    g.best_genes = q.blob(9);
    g.best_design = q.blob(10);
    g.best_normalized = q.blob(11);
    out.push_back(std::move(g));
  }
  if (with_population) {
    Statement members(db_,
                      "SELECT genes, fitness FROM individuals WHERE run_id = ? AND generation = ? "
                      "ORDER BY idx");
    for (auto& g : out) {
      members.bind(1, run).bind(2, static_cast<long long>(g.generation));
      while (members.step()) {
        g.population.push_back(members.blob(0));
        g.fitness.push_back(members.real(1));
      }
      members.reset();
    }
  }
  return out;
}

std::vector<study::FrontPoint> Session::front(long long run, int generation) {
  std::vector<study::FrontPoint> out;
  if (!has_fronts_)
    return out;
  Statement q(db_,
              "SELECT design, objectives FROM fronts WHERE run_id = ? AND generation = ? "
              "ORDER BY idx");
  q.bind(1, run).bind(2, static_cast<long long>(generation));
  while (q.step())
    out.push_back({toDesign(q.blob(0), path()), q.blob(1)});
  return out;
}

std::vector<study::ConstraintValue> Session::constraintValues(long long run,
                                                              const model::DesignVector& design) {
  std::vector<study::ConstraintValue> out;
  if (!has_constraints_)
    return out;
  Statement q(db_,
              "SELECT name, unit, value, lower, upper, margin, violation, detail "
              "FROM constraint_values WHERE run_id = ? AND design = ? ORDER BY rowid");
  q.bind(1, run).bindBlob(2, designValues(design));
  while (q.step()) {
    const auto bound = [&q](int column) {
      return q.isNull(column) ? std::nullopt : std::optional<double>(q.real(column));
    };
    out.push_back(
        {q.text(0), q.text(1), q.real(2), bound(3), bound(4), q.real(5), q.real(6), q.text(7)});
  }
  return out;
}

std::optional<std::array<double, 6>> Session::bestReduction(long long run_id) {
  const RunRecord record = run(run_id);
  const std::vector<GenerationRecord> stored = generations(run_id);
  if (stored.empty() || stored.back().best_normalized.size() != 6)
    return std::nullopt;
  study::EvaluationCache cache;
  loadCache(cache);
  const auto baseline = cache.find(record.model_key, runStudy(run_id).baseline());
  if (!baseline || !baseline->converged)
    return std::nullopt;
  loads::LoadVector best{};
  std::copy(stored.back().best_normalized.begin(), stored.back().best_normalized.end(),
            best.begin());
  return study::reductionPercent(best, baseline->normalized);
}

std::size_t Session::loadCache(study::EvaluationCache& cache) {
  Statement q(db_,
              "SELECT model_key, design, converged, failure, normalized, steady, trim, "
              "trim_iterations, response_solves, wall_ms FROM evaluations");
  std::size_t count = 0;
  while (q.step()) {
    study::DesignResult r;
    r.design = toDesign(q.blob(1), path());
    r.converged = q.integer(2) != 0;
    r.failure = q.text(3);
    r.normalized = toLoads(q.blob(4), path());
    r.steady = toLoads(q.blob(5), path());
    r.trim = toTrim(q.blob(6), path());
    r.trim_iterations = static_cast<int>(q.integer(7));
    r.response_solves = static_cast<int>(q.integer(8));
    r.wall_ms = q.real(9);
    cache.insert(q.text(0), r);
    ++count;
  }
  return count;
}

void Session::storeResponse(std::optional<long long> run, const std::string& label,
                            const std::string& model_key, const model::DesignVector& design,
                            const aeroelastic::Evaluation& e) {
  std::vector<double> hub;
  for (const auto& l : e.hub_loads)
    hub.insert(hub.end(), l.begin(), l.end());
  Statement q(db_,
              "INSERT OR REPLACE INTO responses(run_id, label, model_key, design, psi, tip_flap, "
              "tip_lag, tip_torsion, hub_loads) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)");
  if (run)
    q.bind(1, *run);
  else
    q.bindNull(1);
  q.bind(2, label)
      .bind(3, model_key)
      .bindBlob(4, designValues(design))
      .bindBlob(5, e.psi)
      .bindBlob(6, e.tip_flap)
      .bindBlob(7, e.tip_lag)
      .bindBlob(8, e.tip_torsion)
      .bindBlob(9, hub)
      .run();
}

std::vector<ResponseRecord> Session::responses(std::optional<long long> run) {
  Statement q(db_, run ? "SELECT label, model_key, design, psi, tip_flap, tip_lag, tip_torsion, "
                         "hub_loads FROM responses WHERE run_id = ? ORDER BY id"
                       : "SELECT label, model_key, design, psi, tip_flap, tip_lag, tip_torsion, "
                         "hub_loads FROM responses WHERE run_id IS NULL ORDER BY id");
  if (run)
    q.bind(1, *run);
  std::vector<ResponseRecord> out;
  while (q.step()) {
    ResponseRecord r;
    r.label = q.text(0);
    r.model_key = q.text(1);
    r.design = q.blob(2);
    r.psi = q.blob(3);
    r.tip_flap = q.blob(4);
    r.tip_lag = q.blob(5);
    r.tip_torsion = q.blob(6);
    const std::vector<double> hub = q.blob(7);
    if (hub.size() != 6 * r.psi.size())
      throw DatabaseError(path().string() + ": stored hub loads do not match their azimuths");
    for (std::size_t k = 0; k < r.psi.size(); ++k) {
      loads::LoadVector l{};
      std::copy(hub.begin() + static_cast<std::ptrdiff_t>(6 * k),
                hub.begin() + static_cast<std::ptrdiff_t>(6 * k + 6), l.begin());
      r.hub_loads.push_back(l);
    }
    out.push_back(std::move(r));
  }
  return out;
}

SweepPointRecord sweepPointRecord(const study::SweepPoint& point) {
  SweepPointRecord r;
  r.value = point.value;
  r.converged = point.evaluation.converged;
  r.warm_started = point.warm_started;
  r.failure = point.evaluation.failure;
  if (r.converged) {
    r.amplitude = point.evaluation.vibratory.amplitude;
    r.normalized = point.evaluation.vibratory.normalized;
  }
  r.wall_ms = point.evaluation.wall_ms;
  return r;
}

long long Session::storeSweep(const SweepRecord& sweep) {
  if (readOnly())
    throw DatabaseError(path().string() + ": is read-only: a sweep cannot be stored in it");
  Transaction t(db_);
  const long long id = db_.queryInteger("SELECT coalesce(max(sweep), 0) + 1 FROM sweep_points");
  const std::string created = now();
  Statement q(db_,
              "INSERT INTO sweep_points(sweep, curve, idx, parameter, model, created_at, label, "
              "design, value, converged, warm_started, failure, amplitude, normalized, wall_ms) "
              "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  for (std::size_t c = 0; c < sweep.curves.size(); ++c) {
    const SweepCurveRecord& curve = sweep.curves[c];
    for (std::size_t k = 0; k < curve.points.size(); ++k) {
      const SweepPointRecord& p = curve.points[k];
      q.bind(1, id)
          .bind(2, static_cast<long long>(c))
          .bind(3, static_cast<long long>(k))
          .bind(4, std::string(study::kSweepParameterNames[static_cast<int>(sweep.parameter)]))
          .bind(5, sweep.model)
          .bind(6, created)
          .bind(7, curve.label)
          .bindBlob(8, designValues(curve.design))
          .bind(9, p.value)
          .bind(10, static_cast<long long>(p.converged))
          .bind(11, static_cast<long long>(p.warm_started))
          .bind(12, p.failure)
          .bindBlob(13, loadValues(p.amplitude))
          .bindBlob(14, loadValues(p.normalized))
          .bind(15, p.wall_ms)
          .run();
    }
  }
  t.commit();
  return id;
}

std::vector<SweepRecord> Session::sweeps() {
  std::vector<SweepRecord> out;
  if (db_.queryInteger("SELECT count(*) FROM sqlite_schema WHERE type = 'table' AND "
                       "name = 'sweep_points'") == 0)
    return out;
  Statement q(db_,
              "SELECT sweep, curve, parameter, model, created_at, label, design, value, "
              "converged, warm_started, failure, amplitude, normalized, wall_ms "
              "FROM sweep_points ORDER BY sweep, curve, idx");
  long long curve = -1;
  while (q.step()) {
    if (out.empty() || out.back().id != q.integer(0)) {
      SweepRecord s;
      s.id = q.integer(0);
      const std::string parameter = q.text(2);
      const auto* found = std::find(std::begin(study::kSweepParameterNames),
                                    std::end(study::kSweepParameterNames), parameter);
      if (found == std::end(study::kSweepParameterNames))
        throw DatabaseError(path().string() + ": sweep " + std::to_string(s.id) +
                            ": unknown swept parameter \"" + parameter + "\"");
      s.parameter =
          static_cast<study::SweepParameter>(found - std::begin(study::kSweepParameterNames));
      s.model = q.text(3);
      s.created_at = q.text(4);
      out.push_back(std::move(s));
      curve = -1;
    }
    SweepRecord& s = out.back();
    if (q.integer(1) != curve) {
      curve = q.integer(1);
      s.curves.push_back({q.text(5), toDesign(q.blob(6), path()), {}});
    }
    SweepPointRecord p;
    p.value = q.real(7);
    p.converged = q.integer(8) != 0;
    p.warm_started = q.integer(9) != 0;
    p.failure = q.text(10);
    p.amplitude = toLoads(q.blob(11), path());
    p.normalized = toLoads(q.blob(12), path());
    p.wall_ms = q.real(13);
    s.curves.back().points.push_back(std::move(p));
  }
  return out;
}

}  // namespace rotorstudio::database
