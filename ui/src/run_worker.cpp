#include "rotorstudio/ui/run_worker.hpp"

#include <algorithm>
#include <exception>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>

#include "rotorstudio/database/session.hpp"
#include "rotorstudio/study/study_service.hpp"
#include "rotorstudio/ui/memory_run.hpp"

namespace rotorstudio::ui {

namespace {

// The snapshot of one generation; `baseline` and `best` are the responses to show with it.
RunSnapshot snapshotOf(const study::StudySpec& spec, const study::StudyProgress& p,
                       const CandidateTiming& timing, const AzimuthResponse& baseline,
                       const AzimuthResponse& best) {
  RunSnapshot s;
  s.generation = p.generation;
  s.generations = spec.ga.generations;
  s.best_objective = p.best_objective;
  s.mean_objective = p.mean_objective;
  s.failed = p.failed;
  s.best_design = p.best.design.asArray();
  s.baseline_design = spec.baseline().asArray();
  s.reduction_percent = p.reduction_percent;
  s.evaluations = p.evaluations;
  s.total_evaluations = study::evaluationBudget(spec);  // the GA's or a pagmo optimizer's
  s.computed = p.computed;
  s.wall_s = p.wall_s;
  s.timing = timing;
  s.parallel = std::max(1, std::min(spec.threads, spec.ga.population));
  s.baseline = baseline;
  s.best = best;
  s.front = p.front;
  return s;
}

RunSummary summaryOf(const study::StudySpec& spec, const study::StudyResult& r, long long run_id) {
  RunSummary s;
  s.best_design = r.best.design.asArray();
  s.study = spec;
  s.status = QString::fromLatin1(optim::toString(r.ga.status));
  s.run_id = run_id;
  s.generations = r.history.empty() ? -1 : r.history.back().generation;
  s.best_objective = r.best_objective;
  s.wall_s = r.wall_s;
  return s;
}

}  // namespace

RunWorker::RunWorker(study::StudySpec spec, QString session_path, std::stop_token stop)
    : spec_(std::move(spec)), session_path_(std::move(session_path)), stop_(std::move(stop)) {}

RunWorker::RunWorker(QString session_path, long long run_id, std::stop_token stop)
    : session_path_(std::move(session_path)), stop_(std::move(stop)), resume_run_(run_id) {}

void RunWorker::run() {
  RunSummary summary;
  try {
    summary = session_path_.isEmpty() ? runInMemory() : runInSession();
  } catch (const std::exception& e) {
    summary.status = QStringLiteral("failed");
    summary.message = QString::fromStdString(e.what());
    emit failed(summary.message);
  }
  summary.memory_run = memory_run_;  // null in a session; ended unless refused before it began
  emit finished(summary);
}

RunSummary RunWorker::runInMemory() {
  memory_run_ = std::make_shared<MemoryRun>();
  study::StudyService service(*memory_run_);
  const study::RunOutcome outcome = service.start(spec_, callbacks(), stop_);
  return summaryOf(spec_, outcome.result, 0);
}

study::RunCallbacks RunWorker::callbacks() {
  // The service hands over every response it records (the baseline's, then each new best's
  // before the generation that found it); each snapshot carries the latest two.
  study::RunCallbacks callbacks;
  if (!session_path_.isEmpty())
    callbacks.started = [this](long long id) { emit runStarted(id); };
  callbacks.response = [this](const std::string& label, const aeroelastic::Evaluation& e) {
    (label == "baseline" ? baseline_ : best_) = azimuthResponse(e);
  };
  callbacks.generation = [this](const study::StudyProgress& p) {
    timing_.add(p.batch, spec_.baseline());
    emit generationCompleted(snapshotOf(spec_, p, timing_, baseline_, best_));
  };
  return callbacks;
}

RunSummary RunWorker::runInSession() {
  const std::filesystem::path path = session_path_.toStdString();
  database::Session session = std::filesystem::exists(path) || resume_run_ != 0
                                  ? database::Session::open(path)
                                  : database::Session::create(path, spec_);
  if (session.readOnly())
    throw database::DatabaseError(path.string() + ": is read-only: a run cannot be written to it");
  if (resume_run_ != 0)
    spec_ = session.runStudy(resume_run_);  // the snapshots count its generations
  study::StudyService service(session);
  const study::RunOutcome outcome =
      resume_run_ != 0 ? service.resume(resume_run_, std::nullopt, std::nullopt, callbacks(), stop_)
                       : service.start(spec_, callbacks(), stop_);
  return summaryOf(spec_, outcome.result, outcome.run_id);
}

}  // namespace rotorstudio::ui
