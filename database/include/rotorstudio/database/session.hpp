#pragma once
// Session: one study session database (`*.rotorstudy`, session_schema.hpp): the study as defined,
// its runs, every generation and individual, a pareto run's fronts, the evaluation cache and the
// responses a user looks at. Writers use one transaction per generation (a crash loses at most the
// generation in flight); any number of reader connections may read while a run writes (WAL).
//
// Values are stored exactly: designs, genes and load vectors as blobs of doubles, objectives as
// REAL (an infinite objective, a failed design, as NULL), so a stored evaluation replays bit for
// bit. Every failure throws DatabaseError naming the file.
//
// A run's status: "running" while its process (RunOwner, stored in the row) writes it;
// "interrupted" once that process is gone without finishing it (stored when a session is opened
// read-write, reported so when read-only); "failed" (with the reason) when it could not go on;
// else the GA's final status (completed, stopped, stalled). A finished or failed run is copied
// from the WAL into the main file at once (Connection::checkpoint).
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "rotorstudio/aeroelastic/rotor_evaluation.hpp"
#include "rotorstudio/database/connection.hpp"
#include "rotorstudio/database/sweep_record.hpp"
#include "rotorstudio/study/evaluation_cache.hpp"
#include "rotorstudio/study/run_recorder.hpp"
#include "rotorstudio/study/study_runner.hpp"
#include "rotorstudio/study/study_spec.hpp"

namespace rotorstudio::database {

struct RunRecord {
  long long id = 0;
  std::string status;   // see above
  std::string failure;  // why a failed run could not go on (empty otherwise)
  std::string owner;    // RunOwner::text() of the process writing a running run (else empty)
  std::uint64_t seed = 0;
  int population = 0;
  int generations = 0;       // requested
  int last_generation = -1;  // the last stored generation (-1: none)
  std::string model_key;
  double baseline_objective = 0.0, best_objective = 0.0;
  std::vector<double> best_design;  // EIy, EIz, GJ, mass (empty before the first generation)
  long long evaluations = 0, computed = 0;
  double wall_s = 0.0;
  std::string started_at, finished_at, engine_version;
};

struct GenerationRecord {
  int generation = 0;
  double best = 0.0, mean = 0.0, worst = 0.0;  // +infinity where stored as NULL
  int failed = 0;
  long long evaluations = 0, computed = 0;
  int stall = 0;
  double wall_s = 0.0;
  std::vector<double> best_genes, best_design, best_normalized;
  std::vector<std::vector<double>> population;  // genes, elites first
  std::vector<double> fitness;
};

struct ResponseRecord {
  std::string label, model_key;
  std::vector<double> design, psi, tip_flap, tip_lag, tip_torsion;
  std::vector<loads::LoadVector> hub_loads;
};

// A session is where StudyService records its runs (study::RunRecorder).
class Session final : public study::RunRecorder {
 public:
  // A new session file for `study`; refuses a path that exists (nothing is overwritten). The
  // file is written whole beside `path` (`<path>.<pid>.partial`) and renamed into place, so a
  // process killed while creating it leaves either no file at `path` or a whole session.
  // Opening a file that is refused leaves no `-wal` or `-shm` file beside it that was not there.
  static Session create(const std::filesystem::path& path, const study::StudySpec& study);
  // An existing session, read-write (migrated to the current schema if older) or read-only. A
  // file that cannot be written is opened read-only. Refuses files that are not sessions, are
  // newer, truncated or damaged.
  static Session open(const std::filesystem::path& path, bool read_only = false);

  Connection& connection() { return db_; }
  bool readOnly() const { return db_.readOnly(); }
  const std::filesystem::path& path() const { return db_.path(); }
  std::string name() const override { return path().string(); }

  // The study as the session was created with.
  study::StudySpec study();

  // A new run of `run_study` (its settings as they will run), status "running", owned by this
  // process.
  long long beginRun(const study::StudySpec& run_study, const std::string& model_key) override;
  // Run `run` goes on in this process (a resume) with `run_study` as its definition: status
  // "running", owned by this process. Refuses (DatabaseError) a run that another live process,
  // or one on another host, is running.
  void takeOverRun(long long run, const study::StudySpec& run_study) override;
  // One generation of a run in one transaction: its statistics and best, every individual, a
  // pareto run's front, and every evaluation of its batch (the cache). Replaces a generation
  // already stored (a replay). A pareto run's best, mean and worst are its first objective's
  // (study::StudyProgress), as are the run's best objective and design.
  void recordGeneration(long long run, const study::StudyProgress& progress) override;
  // The run's final status and summary.
  void finishRun(long long run, const study::StudyResult& result) override;
  // The run could not go on: status "failed" with `reason`.
  void failRun(long long run, const std::string& reason) override;
  // Marks the runs still "running" whose process is gone as "interrupted" (Session::open does,
  // read-write); returns how many.
  int markInterrupted();
  // Writes a copy of the whole session to a new file at `target` (Save As) with SQLite's online
  // backup API: a consistent snapshot even while a run writes through another connection, and
  // it works on a read-only session. Refuses a target that exists; on failure nothing is left at
  // `target` and DatabaseError names it.
  void backupTo(const std::filesystem::path& target);

  std::vector<RunRecord> runs();
  RunRecord run(long long id);  // DatabaseError for an unknown id
  study::StudySpec runStudy(long long id) override;
  study::RecordedRun recordedRun(long long id) override;  // from run(id)
  std::vector<GenerationRecord> generations(long long run, bool with_population = false);
  // A pareto run's front of `generation` (study::StudyProgress::front, in its order); empty for
  // other runs, and for a session written before fronts were stored.
  std::vector<study::FrontPoint> front(long long run, int generation);
  // A constrained run's constraints of `design` as stored with its generation (study::
  // ConstraintReport's values, in their order); empty for a design the run did not evaluate, an
  // unconstrained run and a session written before constraints were stored.
  std::vector<study::ConstraintValue> constraintValues(long long run,
                                                       const model::DesignVector& design);

  // The 4/rev reductions (percent) of the run's best design against its baseline, from the
  // stored evaluations; empty when the session does not hold the baseline's loads (runs written
  // before the baseline was stored) or the run has no generation yet.
  std::optional<std::array<double, 6>> bestReduction(long long run);
  // Every stored evaluation into `cache`; returns how many.
  std::size_t loadCache(study::EvaluationCache& cache) override;
  void storeEvaluation(const std::string& model_key, const study::DesignResult& result) override;
  // The azimuthal responses of an evaluated design, under a label unique within the run.
  void storeResponse(std::optional<long long> run, const std::string& label,
                     const std::string& model_key, const model::DesignVector& design,
                     const aeroelastic::Evaluation& evaluation) override;
  std::vector<ResponseRecord> responses(std::optional<long long> run);

  // Stores a flight-condition sweep (every curve and point) in one transaction under a new id,
  // returned; its created_at is now. Upgrades nothing: a read-only session refuses
  // (DatabaseError), and a read-write one is at the current schema.
  long long storeSweep(const SweepRecord& sweep);
  // The stored sweeps, oldest first, each with its curves in their order; none for a file
  // written before sweeps were stored (opened read-only, not upgraded).
  std::vector<SweepRecord> sweeps();

 private:
  Session(Connection db, int schema);
  // Stores the end of a run (status, finish time, no owner) and copies the WAL into the file.
  void endRun(long long run, const std::string& status, const std::string& failure);
  Connection db_;
  int schema_;  // the file's schema version (a read-only one may be older than kSchemaVersion)
  bool has_fronts_ = false;       // whether the file has the fronts table
  bool has_constraints_ = false;  // whether it has the constraint_values table
};

}  // namespace rotorstudio::database
