#include "rotorstudio/ui/run_controller.hpp"

#include <QThread>

#include "rotorstudio/ui/run_worker.hpp"

namespace rotorstudio::ui {

RunController::RunController(QObject* parent) : QObject(parent) {
  qRegisterMetaType<RunSnapshot>();
  qRegisterMetaType<RunSummary>();
}

RunController::~RunController() {
  stopAndWait();
  delete thread_.data();  // its deleteLater may not have been processed yet
}

bool RunController::start(const study::StudySpec& spec, const QString& session_path) {
  if (running_)
    return false;
  stop_ = std::stop_source();
  launch(new RunWorker(spec, session_path, stop_.get_token()));
  return true;
}

bool RunController::resume(const QString& session_path, long long run_id) {
  if (running_)
    return false;
  stop_ = std::stop_source();
  launch(new RunWorker(session_path, run_id, stop_.get_token()));
  return true;
}

void RunController::launch(RunWorker* worker) {
  auto* thread = new QThread;
  thread->setObjectName(QStringLiteral("rotorstudio-run"));
  worker->moveToThread(thread);
  connect(thread, &QThread::started, worker, &RunWorker::run);
  // Direct: quit() is thread-safe, and a queued call would wait for the GUI thread's event loop,
  // which stopAndWait() blocks.
  connect(worker, &RunWorker::finished, thread, &QThread::quit, Qt::DirectConnection);
  connect(thread, &QThread::finished, worker, &QObject::deleteLater);
  connect(thread, &QThread::finished, thread, &QObject::deleteLater);
  // The receiver lives in the GUI thread: these connections are queued.
  connect(worker, &RunWorker::runStarted, this, &RunController::runStarted);
  connect(worker, &RunWorker::generationCompleted, this, &RunController::generationCompleted);
  connect(worker, &RunWorker::failed, this, &RunController::failed);
  connect(worker, &RunWorker::finished, this, &RunController::onWorkerFinished);
  thread_ = thread;
  running_ = true;
  thread->start();
}

void RunController::requestStop() {
  stop_.request_stop();
}

void RunController::stopAndWait() {
  if (!thread_)
    return;
  stop_.request_stop();
  thread_->wait();
}

void RunController::onWorkerFinished(const RunSummary& summary) {
  running_ = false;
  emit finished(summary);
}

}  // namespace rotorstudio::ui
