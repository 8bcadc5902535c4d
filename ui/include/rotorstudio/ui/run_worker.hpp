#pragma once
// RunWorker: one optimization run, executed by run() on the worker thread it was moved to
// (RunController owns the thread). It reads nothing from widgets: the study, the session path and
// the stop token are copied in at construction. With a session path the run goes into that
// session file (study::StudyService on a connection of the worker thread; the file is created if
// missing), otherwise it runs in memory (study::StudyRunner). A resuming worker continues a run
// of a session instead (StudyService::resume: the stored generations replay from the evaluation
// cache, then the run goes on to its requested generations), with the study stored for it.
//
// Responses over azimuth: in a session, the service hands over those of the baseline and of
// every new best design as it records them, before the generation's callback; in memory, the
// worker computes them once per new best (StudyRunner::evaluateInDetail). Either way each
// snapshot carries both responses.
//
// Signals are emitted from the worker thread; receivers in the GUI thread get them queued. Every
// exception ends the run with failed(message) followed by finished (status "failed"); finished is
// always the last signal.
#include <QObject>
#include <QString>

#include <stop_token>

#include "rotorstudio/study/study_spec.hpp"
#include "rotorstudio/ui/run_snapshot.hpp"

namespace rotorstudio::ui {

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

  study::StudySpec spec_;
  QString session_path_;
  std::stop_token stop_;
  long long resume_run_ = 0;  // 0: a new run
};

}  // namespace rotorstudio::ui
