#pragma once
// RunController: starts optimization runs off the GUI thread and relays what they report.
//
// Each run gets a new RunWorker moved to a new QThread: thread started -> worker run, worker
// finished -> thread quit, thread finished -> worker and thread deleteLater. Cancellation is a
// std::stop_source whose token the worker holds; the engine checks it before every evaluation,
// so a stop takes effect within one evaluation per engine thread and the run ends with the last
// complete generation (status "stopped", kept in the session). Snapshots arrive by queued
// connections, so every signal of the controller is emitted on the GUI thread (the thread the
// controller lives in). At most one run at a time.
#include <QObject>
#include <QPointer>
#include <QString>
#include <QThread>

#include <stop_token>

#include "rotorstudio/study/study_spec.hpp"
#include "rotorstudio/ui/run_snapshot.hpp"

namespace rotorstudio::ui {

class RunWorker;

class RunController : public QObject {
  Q_OBJECT

 public:
  explicit RunController(QObject* parent = nullptr);
  // Stops a run still going and waits for its thread.
  ~RunController() override;

  // Starts `spec` (validated by the worker: an invalid study ends in failed()) in memory, or as a
  // new run of the session at `session_path` (created if missing). Returns false, doing nothing,
  // while a run is going.
  bool start(const study::StudySpec& spec, const QString& session_path = {});
  // Continues run `run_id` of the session at `session_path` (RunWorker's resuming mode): its
  // stored generations replay without computing, and it goes on to its requested generations.
  // Returns false, doing nothing, while a run is going.
  bool resume(const QString& session_path, long long run_id);
  // Asks the run to stop; returns at once. finished() follows with status "stopped".
  void requestStop();
  // Asks the run to stop and blocks until its thread has ended (window close). Signals the run
  // emitted meanwhile are still delivered by the event loop afterwards.
  void stopAndWait();

  // True from start() until finished() has been emitted.
  bool isRunning() const { return running_; }
  // The thread of the current run (null when none is alive), for tests and diagnostics.
  QThread* workerThread() const { return thread_; }

 signals:
  void runStarted(qint64 run_id);
  void generationCompleted(const rotorstudio::ui::RunSnapshot& snapshot);
  void failed(const QString& message);
  void finished(const rotorstudio::ui::RunSummary& summary);

 private:
  // Runs `worker` on a new thread (the lifecycle above); the controller takes it.
  void launch(RunWorker* worker);
  void onWorkerFinished(const RunSummary& summary);

  QPointer<QThread> thread_;
  std::stop_source stop_;
  bool running_ = false;
};

}  // namespace rotorstudio::ui
