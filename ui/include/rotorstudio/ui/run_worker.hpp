#pragma once
// RunWorker: one optimization run, executed by run() on the worker thread it was moved to
// (RunController owns the thread). It reads nothing from widgets: the study, the session path and
// the stop token are copied in at construction. The run goes through study::StudyService: with a
// session path into that session file (on a connection of the worker thread; the file is created
// if missing), otherwise into a MemoryRun, handed over with the run's summary so that the window
// can save it into a session later. A resuming worker continues a run
// of a session instead (StudyService::resume: the stored generations replay from the evaluation
// cache, then the run goes on to its requested generations), with the study stored for it.
//
// Responses over azimuth: the service hands over those of the baseline and of every new best
// design as it records them, before the generation's callback; each snapshot carries both.
//
// Signals are emitted from the worker thread; receivers in the GUI thread get them queued. Every
// exception ends the run with failed(message) followed by finished (status "failed"); finished is
// always the last signal.
#include <QObject>
#include <QString>

#include <memory>
#include <stop_token>

#include "rotorstudio/study/study_service.hpp"
#include "rotorstudio/study/study_spec.hpp"
#include "rotorstudio/ui/run_snapshot.hpp"

namespace rotorstudio::ui {

class MemoryRun;

class RunWorker : public QObject {
  Q_OBJECT

 public:
  RunWorker(study::StudySpec spec, QString session_path, std::stop_token stop);
  // Resumes run `run_id` of the session at `session_path`.
  RunWorker(QString session_path, long long run_id, std::stop_token stop);

 public slots:
  void run();

 signals:
  // The session's id of the run (session runs only), before its first generation.
  void runStarted(qint64 run_id);
  void generationCompleted(const rotorstudio::ui::RunSnapshot& snapshot);
  void failed(const QString& message);
  void finished(const rotorstudio::ui::RunSummary& summary);

 private:
  RunSummary runInMemory();
  RunSummary runInSession();
  // What the service reports, turned into this worker's signals.
  study::RunCallbacks callbacks();

  study::StudySpec spec_;
  QString session_path_;
  std::stop_token stop_;
  long long resume_run_ = 0;               // 0: a new run
  std::shared_ptr<MemoryRun> memory_run_;  // the run without a session path
  AzimuthResponse baseline_, best_;        // the latest responses recorded
  CandidateTiming timing_;
};

}  // namespace rotorstudio::ui
