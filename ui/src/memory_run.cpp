#include "rotorstudio/ui/memory_run.hpp"

#include <algorithm>
#include <stdexcept>

#include "rotorstudio/database/session.hpp"

namespace rotorstudio::ui {

long long MemoryRun::beginRun(const study::StudySpec& run_study, const std::string& model_key) {
  study_ = run_study;
  model_key_ = model_key;
  return kRunId;
}

study::StudySpec MemoryRun::runStudy(long long) {
  if (!study_)
    throw std::runtime_error(name() + ": has not begun");
  return *study_;
}

study::RecordedRun MemoryRun::recordedRun(long long) {
  return {model_key_, 0, 0.0};
}

void MemoryRun::takeOverRun(long long, const study::StudySpec&) {
  throw std::runtime_error(name() + ": cannot be resumed (save it in a session first)");
}

std::size_t MemoryRun::loadCache(study::EvaluationCache&) {
  return 0;
}

void MemoryRun::storeEvaluation(const std::string& model_key, const study::DesignResult& result) {
  records_.emplace_back(StoredEvaluation{model_key, result});
}

void MemoryRun::storeResponse(std::optional<long long>, const std::string& label,
                              const std::string& model_key, const model::DesignVector& design,
                              const aeroelastic::Evaluation& evaluation) {
  records_.emplace_back(Response{label, model_key, design, evaluation});
}

void MemoryRun::recordGeneration(long long, const study::StudyProgress& progress) {
  records_.emplace_back(progress);
}

void MemoryRun::finishRun(long long, const study::StudyResult& result) {
  result_ = result;
}

void MemoryRun::failRun(long long, const std::string& reason) {
  failure_ = reason;
}

std::size_t MemoryRun::generations() const {
  return static_cast<std::size_t>(std::count_if(
      records_.begin(), records_.end(),
      [](const Record& r) { return std::holds_alternative<study::StudyProgress>(r); }));
}

long long MemoryRun::saveInto(database::Session& session) const {
  if (!ended())
    throw std::logic_error(name() + ": has not ended, it cannot be saved yet");
  const long long id = session.beginRun(*study_, model_key_);
  for (const Record& record : records_) {
    if (const auto* r = std::get_if<Response>(&record))
      session.storeResponse(id, r->label, r->model_key, r->design, r->evaluation);
    else if (const auto* e = std::get_if<StoredEvaluation>(&record))
      session.storeEvaluation(e->model_key, e->result);
    else
      session.recordGeneration(id, std::get<study::StudyProgress>(record));
  }
  if (result_)
    session.finishRun(id, *result_);
  else
    session.failRun(id, *failure_);
  return id;
}

}  // namespace rotorstudio::ui
