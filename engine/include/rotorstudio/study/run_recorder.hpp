#pragma once
// RunRecorder: where a study's runs are recorded as they go (StudyService). A session database
// implements it (database::Session: one transaction per generation); the engine knows nothing
// of how. Every method throws (std::runtime_error or a subclass naming the store) when the
// record cannot be written or read.
#include <cstddef>
#include <optional>
#include <string>

#include "rotorstudio/aeroelastic/rotor_evaluation.hpp"
#include "rotorstudio/model/design_vector.hpp"
#include "rotorstudio/study/design_result.hpp"
#include "rotorstudio/study/evaluation_cache.hpp"
#include "rotorstudio/study/study_runner.hpp"
#include "rotorstudio/study/study_spec.hpp"

namespace rotorstudio::study {

// What a stored run had done before this process continues it.
struct RecordedRun {
  std::string model_key;  // StudyRunner::modelKey of the run's model
  long long computed = 0;
  double wall_s = 0.0;
};

class RunRecorder {
 public:
  virtual ~RunRecorder() = default;

  // The store, for messages (a session file's path).
  virtual std::string name() const = 0;
  // A new run of `run_study` (its settings as they will run), owned by this process; its id.
  virtual long long beginRun(const StudySpec& run_study, const std::string& model_key) = 0;
  // The study run `run` was recorded with, and what it had done.
  virtual StudySpec runStudy(long long run) = 0;
  virtual RecordedRun recordedRun(long long run) = 0;
  // Run `run` goes on in this process with `run_study` (a resume, possibly extended); refused
  // while another live process writes it.
  virtual void takeOverRun(long long run, const StudySpec& run_study) = 0;
  // Every stored evaluation into `cache`; returns how many.
  virtual std::size_t loadCache(EvaluationCache& cache) = 0;
  virtual void storeEvaluation(const std::string& model_key, const DesignResult& result) = 0;
  // The azimuthal responses of an evaluated design, under a label unique within the run.
  virtual void storeResponse(std::optional<long long> run, const std::string& label,
                             const std::string& model_key, const model::DesignVector& design,
                             const aeroelastic::Evaluation& evaluation) = 0;
  // One generation: its statistics and best, every individual, every evaluation of its batch.
  virtual void recordGeneration(long long run, const StudyProgress& progress) = 0;
  virtual void finishRun(long long run, const StudyResult& result) = 0;
  // The run could not go on.
  virtual void failRun(long long run, const std::string& reason) = 0;

 protected:
  RunRecorder() = default;
  RunRecorder(const RunRecorder&) = default;
  RunRecorder& operator=(const RunRecorder&) = default;
};

}  // namespace rotorstudio::study
