#pragma once
// DesignEvaluator: runs compareDesigns off the GUI thread (QtConcurrent, watched by a
// QFutureWatcher) and reports on the GUI thread: finished with the comparison, failed with the
// engine's message (never an exception into Qt), or cancelled. One comparison at a time. The
// job holds copies of the study and the designs only; cancelling is a std::stop_source checked
// between evaluations, so the evaluation in progress ends first.
#include <QFutureWatcher>
#include <QObject>

#include <stop_token>
#include <vector>

#include "rotorstudio/ui/design_comparison.hpp"

namespace rotorstudio::ui {

class DesignEvaluator : public QObject {
  Q_OBJECT

 public:
  explicit DesignEvaluator(QObject* parent = nullptr);
  // Cancels a comparison going and waits for it.
  ~DesignEvaluator() override;

  // Starts comparing; returns false, doing nothing, while a comparison is going.
  bool start(const study::StudySpec& study, std::vector<NamedDesign> designs);
  void cancel();
  bool isBusy() const { return watcher_->isRunning(); }

 signals:
  void finished(const rotorstudio::ui::Comparison& comparison);
  void failed(const QString& message);
  void cancelled();

 private:
  struct Outcome {
    std::optional<Comparison> comparison;
    QString error;
  };
  void onFinished();

  QFutureWatcher<Outcome>* watcher_ = nullptr;
  std::stop_source stop_;
};

}  // namespace rotorstudio::ui
