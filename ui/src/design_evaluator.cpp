#include "rotorstudio/ui/design_evaluator.hpp"

#include <QtConcurrent/QtConcurrentRun>

#include <exception>

namespace rotorstudio::ui {

DesignEvaluator::DesignEvaluator(QObject* parent)
    : QObject(parent), watcher_(new QFutureWatcher<Outcome>(this)) {
  connect(watcher_, &QFutureWatcher<Outcome>::finished, this, &DesignEvaluator::onFinished);
}

DesignEvaluator::~DesignEvaluator() {
  stop_.request_stop();
  watcher_->waitForFinished();
}

bool DesignEvaluator::start(const study::StudySpec& study, std::vector<NamedDesign> designs) {
  if (isBusy())
    return false;
  stop_ = std::stop_source();
  watcher_->setFuture(QtConcurrent::run(
      [study, designs = std::move(designs), stop = stop_.get_token()]() -> Outcome {
        try {
          return {compareDesigns(study, designs, stop), {}};
        } catch (const std::exception& e) {
          return {std::nullopt, QString::fromStdString(e.what())};
        }
      }));
  return true;
}

void DesignEvaluator::cancel() {
  stop_.request_stop();
}

void DesignEvaluator::onFinished() {
  const Outcome outcome = watcher_->result();
  if (!outcome.error.isEmpty())
    emit failed(outcome.error);
  else if (outcome.comparison)
    emit finished(*outcome.comparison);
  else
    emit cancelled();
}

}  // namespace rotorstudio::ui
