#pragma once
// SweepRunner: a flight-condition sweep of several designs off the GUI thread (QtConcurrent,
// watched by a QFutureWatcher). Each design is applied to the request's rotor and swept with the
// engine's study::runFlightSweep (every point warm-started from the last converged one before
// it), with the default evaluation options, as `rotorstudio-cli sweep` does: the same rotor,
// design and range give the same numbers. The designs go one after the other, in order.
//
// Reports on the GUI thread: pointComputed after every point (its curve, the point, the points
// done of all the sweep's), then finished with the whole sweep, cancelled with the points done,
// or failed with the engine's message (a design the rotor's rules refuse; never an exception into
// Qt). One sweep at a time. The job holds copies only; cancelling is a std::stop_source checked
// between points, so the point in progress ends first.
#include <QFutureWatcher>
#include <QObject>
#include <QString>

#include <cstddef>
#include <stop_token>
#include <vector>

#include "rotorstudio/database/sweep_record.hpp"
#include "rotorstudio/model/rotor_spec.hpp"
#include "rotorstudio/ui/design_comparison.hpp"

namespace rotorstudio::ui {

struct SweepRequest {
  model::RotorSpec rotor;  // its analysis (inflow, aerodynamics) is the model swept
  study::SweepRange range;
  std::vector<NamedDesign> designs;  // a curve each, in this order
};

class SweepRunner : public QObject {
  Q_OBJECT

 public:
  explicit SweepRunner(QObject* parent = nullptr);
  // Cancels a sweep going and waits for it.
  ~SweepRunner() override;

  // Starts the sweep; returns false, doing nothing, while one is going or when the request has
  // no design or no point.
  bool start(const SweepRequest& request);
  void cancel();
  bool isBusy() const { return watcher_->isRunning(); }

 signals:
  void pointComputed(int curve, const rotorstudio::database::SweepPointRecord& point, int done,
                     int total);
  void finished(const rotorstudio::database::SweepRecord& sweep);
  void cancelled(const rotorstudio::database::SweepRecord& partial);
  void failed(const QString& message);

 private:
  struct Outcome {
    database::SweepRecord sweep;
    bool cancelled = false;
    QString error;
  };
  void onFinished();

  QFutureWatcher<Outcome>* watcher_ = nullptr;
  std::stop_source stop_;
};

}  // namespace rotorstudio::ui
