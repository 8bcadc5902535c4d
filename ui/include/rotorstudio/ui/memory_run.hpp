#pragma once
// MemoryRun: a run kept in memory, recorded as study::StudyService records a run into a session
// (the window's runs without a session file), so that it can be written into a session later
// (File > Save session as). It holds what a session would: the run's study and model key, the
// responses and evaluations stored, every generation (with its individuals and batch), and how
// the run ended.
//
// The worker thread records into it while the run goes; once the run has ended (finishRun or
// failRun) it is read only, from any thread. It cannot be resumed: takeOverRun throws.
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "rotorstudio/study/run_recorder.hpp"

namespace rotorstudio::database {
class Session;
}

namespace rotorstudio::ui {

class MemoryRun final : public study::RunRecorder {
 public:
  // The id beginRun gives (a run in memory is the only one of its store).
  static constexpr long long kRunId = 1;

  std::string name() const override { return "the run in memory"; }
  long long beginRun(const study::StudySpec& run_study, const std::string& model_key) override;
  study::StudySpec runStudy(long long run) override;
  study::RecordedRun recordedRun(long long run) override;
  void takeOverRun(long long run, const study::StudySpec& run_study) override;
  std::size_t loadCache(study::EvaluationCache& cache) override;
  void storeEvaluation(const std::string& model_key, const study::DesignResult& result) override;
  void storeResponse(std::optional<long long> run, const std::string& label,
                     const std::string& model_key, const model::DesignVector& design,
                     const aeroelastic::Evaluation& evaluation) override;
  void recordGeneration(long long run, const study::StudyProgress& progress) override;
  void finishRun(long long run, const study::StudyResult& result) override;
  void failRun(long long run, const std::string& reason) override;

  // Whether the run has begun and ended (only such a run can be saved).
  bool ended() const { return study_.has_value() && (result_.has_value() || failure_.has_value()); }
  // The generations recorded.
  std::size_t generations() const;

  // Writes the run into `session` as a new run of it, in the order it was recorded (its row,
  // responses, evaluations, generations, end), and returns its id there. Throws std::logic_error
  // for a run that has not ended, and what the session throws when it cannot be written.
  long long saveInto(database::Session& session) const;

 private:
  struct Response {
    std::string label, model_key;
    model::DesignVector design;
    aeroelastic::Evaluation evaluation;
  };
  struct StoredEvaluation {
    std::string model_key;
    study::DesignResult result;
  };
  using Record = std::variant<Response, StoredEvaluation, study::StudyProgress>;

  std::optional<study::StudySpec> study_;
  std::string model_key_;
  std::vector<Record> records_;
  std::optional<study::StudyResult> result_;
  std::optional<std::string> failure_;
};

}  // namespace rotorstudio::ui
