#include "rotorstudio/ui/sensitivity_panel.hpp"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableView>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include <exception>

#include "rotorstudio/aeroelastic/rotor_evaluation.hpp"
#include "rotorstudio/ui/design_comparison.hpp"
#include "rotorstudio/ui/sensitivity_table_model.hpp"

namespace rotorstudio::ui {

SensitivityPanel::SensitivityPanel(QWidget* parent)
    : QWidget(parent), watcher_(new QFutureWatcher<Outcome>(this)) {
  setObjectName(QStringLiteral("sensitivityPanel"));
  compute_ = new QPushButton(tr("Sensitivities of the hand design"), this);
  compute_->setObjectName(QStringLiteral("sensitivityButton"));
  compute_->setToolTip(
      tr("Central differences on warm-started evaluations, each checked by step halving "
         "(rotorstudio-cli sensitivity): 17 evaluations"));
  message_ = new QLabel(
      tr("Elasticities (x / f) df/dx, dimensionless: the percent change of each 4/rev load and "
         "objective for a 1 % change of each design variable."),
      this);
  message_->setObjectName(QStringLiteral("sensitivityMessage"));
  message_->setWordWrap(true);
  model_ = new SensitivityTableModel(this);
  table_ = new QTableView(this);
  table_->setObjectName(QStringLiteral("sensitivityTable"));
  table_->setModel(model_);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  auto* row = new QHBoxLayout;
  row->addWidget(compute_);
  row->addWidget(message_, 1);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addLayout(row);
  layout->addWidget(table_, 1);
  connect(compute_, &QPushButton::clicked, this, &SensitivityPanel::computeRequested);
  connect(watcher_, &QFutureWatcher<Outcome>::finished, this, &SensitivityPanel::onFinished);
}

SensitivityPanel::~SensitivityPanel() {
  watcher_->waitForFinished();
}

bool SensitivityPanel::start(const study::StudySpec& study, const model::DesignVector& design,
                             const QString& label) {
  if (isBusy())
    return false;
  label_ = tr("%1 (%2)").arg(label, modelName(study.rotor.analysis));
  message_->setText(tr("Computing the sensitivities of the %1...").arg(label_));
  compute_->setEnabled(false);
  const model::RotorSpec rotor = study::conditionStudy(study, 0).rotor;
  const model::DesignVector baseline = study.baseline();
  watcher_->setFuture(QtConcurrent::run([rotor, baseline, design]() -> Outcome {
    try {
      const aeroelastic::Evaluation b =
          aeroelastic::evaluateRotor(model::applyDesign(rotor, baseline, "baseline"));
      if (!b.converged)
        return {std::nullopt, {}, QString::fromStdString("the baseline: " + b.failure)};
      // The baseline's evaluation serves a baseline design's centre: not computed twice.
      return {study::designSensitivities(rotor, design, b.vibratory.normalized,
                                         study::defaultRelativeStep(),
                                         design == baseline ? &b : nullptr),
              b.vibratory.normalized,
              {}};
    } catch (const std::exception& e) {
      return {std::nullopt, {}, QString::fromStdString(e.what())};
    }
  }));
  return true;
}

QString SensitivityPanel::message() const {
  return message_->text();
}

void SensitivityPanel::onFinished() {
  const Outcome outcome = watcher_->result();
  compute_->setEnabled(true);
  if (!outcome.sensitivities) {
    model_->clear();
    message_->setText(tr("The sensitivities could not be computed: %1").arg(outcome.error));
    emit failed(message_->text());
    return;
  }
  model_->setSensitivities(*outcome.sensitivities, outcome.baseline);
  message_->setText(
      tr("Elasticities (x / f) df/dx of the %1, dimensionless: the percent change of each "
         "output for a 1 % change of each variable (red raises, blue lowers; the tooltip "
         "gives df/dx)")
          .arg(label_));
  emit finished();
}

}  // namespace rotorstudio::ui
