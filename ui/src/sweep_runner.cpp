#include "rotorstudio/ui/sweep_runner.hpp"

#include <QMetaObject>
#include <QtConcurrent/QtConcurrentRun>

#include <exception>

namespace rotorstudio::ui {

SweepRunner::SweepRunner(QObject* parent)
    : QObject(parent), watcher_(new QFutureWatcher<Outcome>(this)) {
  connect(watcher_, &QFutureWatcher<Outcome>::finished, this, &SweepRunner::onFinished);
}

SweepRunner::~SweepRunner() {
  stop_.request_stop();
  watcher_->waitForFinished();
}

bool SweepRunner::start(const SweepRequest& request) {
  if (isBusy() || request.designs.empty() || request.range.values.empty())
    return false;
  stop_ = std::stop_source();
  const int total = static_cast<int>(request.designs.size() * request.range.values.size());
  watcher_->setFuture(
      QtConcurrent::run([this, request, total, stop = stop_.get_token()]() -> Outcome {
        Outcome out;
        out.sweep.parameter = request.range.parameter;
        out.sweep.model = modelName(request.rotor.analysis).toStdString();
        int done = 0;
        try {
          for (std::size_t c = 0; c < request.designs.size() && !stop.stop_requested(); ++c) {
            const NamedDesign& d = request.designs[c];
            const std::string label = d.label.toStdString();
            const model::RotorSpec rotor = model::applyDesign(request.rotor, d.design, label);
            out.sweep.curves.push_back({label, d.design, {}});
            const auto observe = [&](const study::SweepPoint& p, std::size_t, std::size_t) {
              database::SweepPointRecord record = database::sweepPointRecord(p);
              out.sweep.curves.back().points.push_back(record);
              ++done;
              // Posted to the GUI thread; dropped if the runner is gone by then.
              QMetaObject::invokeMethod(
                  this,
                  [this, c, record, done, total] {
                    emit pointComputed(static_cast<int>(c), record, done, total);
                  },
                  Qt::QueuedConnection);
            };
            study::runFlightSweep(rotor, request.range, {}, observe, stop);
          }
        } catch (const std::exception& e) {
          out.error = QString::fromStdString(e.what());
        }
        out.cancelled = stop.stop_requested() && done < total;
        return out;
      }));
  return true;
}

void SweepRunner::cancel() {
  stop_.request_stop();
}

void SweepRunner::onFinished() {
  const Outcome outcome = watcher_->result();
  if (!outcome.error.isEmpty())
    emit failed(outcome.error);
  else if (outcome.cancelled)
    emit cancelled(outcome.sweep);
  else
    emit finished(outcome.sweep);
}

}  // namespace rotorstudio::ui
