#include "rotorstudio/ui/explore_panel.hpp"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTabWidget>
#include <QTableView>
#include <QVBoxLayout>

#include <initializer_list>

#include "rotorstudio/ui/airloads_plots.hpp"
#include "rotorstudio/ui/choice_box.hpp"
#include "rotorstudio/ui/comparison_plot.hpp"
#include "rotorstudio/ui/comparison_table_model.hpp"
#include "rotorstudio/ui/design_evaluator.hpp"
#include "rotorstudio/ui/design_spin_box.hpp"
#include "rotorstudio/ui/sensitivity_panel.hpp"
#include "rotorstudio/ui/tip_vortex_plot.hpp"

namespace rotorstudio::ui {

ExplorePanel::ExplorePanel(StudySource current_study, QWidget* parent)
    : QWidget(parent), current_study_(std::move(current_study)) {
  setObjectName(QStringLiteral("explorePanel"));
  evaluator_ = new DesignEvaluator(this);
  model_ = new ComparisonTableModel(this);
  const std::optional<study::StudySpec> study = current_study_(nullptr);
  const model::DesignVector baseline =
      study ? study->baseline() : model::DesignVector{1.0, 1.0, 1.0, 1.0};

  auto* design = new QGroupBox(tr("Design set by hand (model units)"), this);
  auto* grid = new QGridLayout(design);
  const auto values = baseline.asArray();
  for (std::size_t k = 0; k < 4; ++k) {
    const QString name = QString::fromLatin1(model::kDesignVariableNames[k]);
    hand_[k] = designSpinBox(values[k], design);
    hand_[k]->setObjectName(QStringLiteral("hand") + name);
    hand_[k]->setValue(values[k]);
    grid->addWidget(new QLabel(name, design), 0, 2 * static_cast<int>(k));
    grid->addWidget(hand_[k], 0, 2 * static_cast<int>(k) + 1);
  }
  baseline_ = new QPushButton(tr("Baseline"), design);
  take_best_ = new QPushButton(tr("Run's best"), design);
  grid->addWidget(baseline_, 1, 0, 1, 2);
  grid->addWidget(take_best_, 1, 2, 1, 2);

  inflow_ = choiceBox(inflowChoices(), this, QStringLiteral("exploreInflow"));
  if (study)
    selectChoice(inflow_, static_cast<int>(study->rotor.analysis.inflow));
  evaluate_ = new QPushButton(tr("Evaluate: baseline, run's best, hand design"), this);
  evaluate_->setObjectName(QStringLiteral("evaluateButton"));
  evaluate_->setToolTip(tr("With the settings and rotor a Run would use, and this inflow"));
  cross_ = new QPushButton(tr("Cross-evaluate the run's best with this inflow"), this);
  cross_->setObjectName(QStringLiteral("crossEvaluateButton"));
  cross_->setToolTip(
      tr("The run's best design and its baseline, with the run's own rotor and "
         "model but this inflow (the paper's Fig. 3 and 5)"));
  cancel_ = new QPushButton(tr("Cancel"), this);
  auto* actions = new QHBoxLayout;
  actions->addWidget(new QLabel(tr("Inflow"), this));
  actions->addWidget(inflow_);
  for (QPushButton* b : {evaluate_, cross_, cancel_})
    actions->addWidget(b);
  actions->addStretch(1);

  message_ = new QLabel(this);
  message_->setObjectName(QStringLiteral("exploreMessage"));
  message_->setWordWrap(true);
  message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  auto* table = new QTableView(this);
  table->setObjectName(QStringLiteral("comparisonTable"));
  table->setModel(model_);
  table->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  table->setSizeAdjustPolicy(QAbstractScrollArea::AdjustToContents);  // every row in view
  plot_ = new ComparisonPlot(this);

  // The airloads of the last design evaluated (the hand design, or the run's best when
  // cross-evaluated): spanwise at a chosen azimuth, and the inflow over the disk.
  auto* airloads = new QWidget(this);
  azimuth_ = new QDoubleSpinBox(airloads);
  azimuth_->setObjectName(QStringLiteral("airloadsAzimuth"));
  azimuth_->setRange(0.0, 355.0);
  azimuth_->setSingleStep(5.0);
  azimuth_->setDecimals(1);
  azimuth_->setWrapping(true);
  azimuth_->setSuffix(tr(" deg"));
  azimuth_->setValue(90.0);
  azimuth_->setToolTip(tr("Blade azimuth psi of the spanwise airloads (0 aft, 90 advancing)"));
  spanwise_ = new SpanwiseAirloadsPlot(airloads);
  disk_ = new InflowDiskMap(airloads);
  auto* azimuth_row = new QHBoxLayout;
  azimuth_row->addWidget(new QLabel(tr("Spanwise airloads at azimuth"), airloads));
  azimuth_row->addWidget(azimuth_);
  azimuth_row->addStretch(1);
  auto* airloads_plots = new QHBoxLayout;
  airloads_plots->addWidget(spanwise_, 3);
  airloads_plots->addWidget(disk_, 2);
  auto* airloads_layout = new QVBoxLayout(airloads);
  airloads_layout->setContentsMargins(0, 0, 0, 0);
  airloads_layout->addLayout(azimuth_row);
  airloads_layout->addLayout(airloads_plots, 1);
  views_ = new QTabWidget(this);
  views_->setObjectName(QStringLiteral("exploreViews"));
  views_->addTab(plot_, tr("4/rev hub loads"));
  views_->addTab(airloads, tr("Airloads of the last design"));
  auto* wake = new QWidget(this);
  wake_top_ = new TipVortexPlot(TipVortexPlot::View::Top, wake);
  wake_side_ = new TipVortexPlot(TipVortexPlot::View::Side, wake);
  auto* wake_layout = new QHBoxLayout(wake);
  wake_layout->setContentsMargins(0, 0, 0, 0);
  wake_layout->addWidget(wake_top_, 1);
  wake_layout->addWidget(wake_side_, 1);
  views_->addTab(wake, tr("Free-wake tip vortices"));
  sensitivity_ = new SensitivityPanel(this);
  views_->addTab(sensitivity_, tr("Sensitivities"));

  auto* layout = new QVBoxLayout(this);
  layout->addWidget(design);
  layout->addLayout(actions);
  layout->addWidget(message_);
  layout->addWidget(table);
  layout->addWidget(views_, 1);

  connect(baseline_, &QPushButton::clicked, this, [this] {
    if (const auto s = current_study_(nullptr))
      setHandDesign(s->baseline());
  });
  connect(take_best_, &QPushButton::clicked, this, [this] {
    if (run_best_)
      setHandDesign(run_best_->design);
  });
  for (LivePlot* p :
       std::initializer_list<LivePlot*>{plot_, spanwise_, disk_, wake_top_, wake_side_}) {
    connect(p, &LivePlot::exported, this,
            [this](const QString& text) { showMessage(text, false); });
  }
  connect(azimuth_, &QDoubleSpinBox::valueChanged, this, [this](double psi) {
    spanwise_->setAzimuth(psi);
    spanwise_->replotIfDirty();
  });
  connect(sensitivity_, &SensitivityPanel::computeRequested, this,
          &ExplorePanel::computeSensitivities);
  connect(sensitivity_, &SensitivityPanel::failed, this,
          [this](const QString& text) { showMessage(text, true); });
  connect(evaluate_, &QPushButton::clicked, this, &ExplorePanel::evaluate);
  connect(cross_, &QPushButton::clicked, this, &ExplorePanel::crossEvaluate);
  connect(cancel_, &QPushButton::clicked, this, &ExplorePanel::cancel);
  connect(evaluator_, &DesignEvaluator::finished, this, &ExplorePanel::showComparison);
  connect(evaluator_, &DesignEvaluator::failed, this, [this](const QString& text) {
    showMessage(tr("The evaluation failed: %1").arg(text), true);
    updateButtons();
  });
  connect(evaluator_, &DesignEvaluator::cancelled, this, [this] {
    showMessage(tr("Cancelled."), false);
    updateButtons();
  });
  updateButtons();
}

void ExplorePanel::showComparison(const Comparison& c) {
  model_->setComparison(c);
  plot_->setComparison(c);
  spanwise_->setAirloads(c.airloads);
  spanwise_->setAzimuth(azimuth_->value());
  disk_->setAirloads(c.airloads);
  wake_top_->setWake(c.wake);
  wake_side_->setWake(c.wake);
  for (LivePlot* p :
       std::initializer_list<LivePlot*>{plot_, spanwise_, disk_, wake_top_, wake_side_}) {
    p->setSubject(c.model);
    p->replotIfDirty();  // one result: no refresher needed
  }
  showMessage(tr("Evaluated with %1").arg(c.model), false);
  updateButtons();
}

void ExplorePanel::setRunBest(long long run_id, const model::DesignVector& best,
                              const study::StudySpec& run) {
  run_best_ = RunBest{run_id == 0 ? tr("best of the last run") : tr("best of run %1").arg(run_id),
                      best, run};
  updateButtons();
}

void ExplorePanel::clearRunBest() {
  run_best_.reset();
  updateButtons();
}

void ExplorePanel::setHandDesign(const model::DesignVector& x) {
  const auto values = x.asArray();
  for (std::size_t k = 0; k < 4; ++k)
    hand_[k]->setValue(values[k]);
}

model::DesignVector ExplorePanel::handDesign() const {
  return {hand_[0]->value(), hand_[1]->value(), hand_[2]->value(), hand_[3]->value()};
}

model::InflowKind ExplorePanel::chosenInflow() const {
  return selectedChoice<model::InflowKind>(inflow_);
}

std::optional<study::StudySpec> ExplorePanel::studyWithChosenInflow() {
  QString error;
  std::optional<study::StudySpec> study = current_study_(&error);
  if (!study) {
    showMessage(tr("Settings refused: %1").arg(error), true);
    return std::nullopt;
  }
  study->rotor.analysis.inflow = chosenInflow();
  return study;
}

bool ExplorePanel::evaluate() {
  std::optional<study::StudySpec> study = studyWithChosenInflow();
  if (!study)
    return false;
  std::vector<NamedDesign> designs;
  if (run_best_)
    designs.push_back({run_best_->label, run_best_->design});
  designs.push_back({tr("hand design"), handDesign()});
  return startComparison(std::move(*study), std::move(designs), tr("the designs"));
}

bool ExplorePanel::computeSensitivities() {
  const std::optional<study::StudySpec> study = studyWithChosenInflow();
  if (!study)
    return false;
  if (!sensitivity_->start(*study, handDesign(), tr("hand design"))) {
    showMessage(tr("Sensitivities are being computed: wait for them."), true);
    return false;
  }
  return true;
}

bool ExplorePanel::crossEvaluate() {
  if (!run_best_) {
    showMessage(tr("Select a run with a best design to cross-evaluate it."), true);
    return false;
  }
  study::StudySpec study = run_best_->study;
  study.rotor.analysis.inflow = chosenInflow();
  return startComparison(std::move(study), {{run_best_->label, run_best_->design}},
                         tr("the %1 with %2 inflow").arg(run_best_->label, inflow_->currentText()));
}

bool ExplorePanel::startComparison(study::StudySpec study, std::vector<NamedDesign> designs,
                                   const QString& what) {
  if (!evaluator_->start(study, std::move(designs))) {
    showMessage(tr("An evaluation is going: wait for it or cancel it."), true);
    return false;
  }
  showMessage(tr("Evaluating %1 in the background...").arg(what), false);
  updateButtons();
  return true;
}

void ExplorePanel::cancel() {
  evaluator_->cancel();
}

QString ExplorePanel::message() const {
  return message_->text();
}

void ExplorePanel::showMessage(const QString& text, bool error) {
  message_->setText(text);
  message_->setStyleSheet(error ? QStringLiteral("color: #b00020;") : QString());
  if (error)
    emit errorShown(text);
}

void ExplorePanel::updateButtons() {
  const bool busy = evaluator_->isBusy();
  evaluate_->setEnabled(!busy);
  cross_->setEnabled(!busy && run_best_.has_value());
  take_best_->setEnabled(run_best_.has_value());
  cancel_->setEnabled(busy);
}

}  // namespace rotorstudio::ui
