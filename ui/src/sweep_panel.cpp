#include "rotorstudio/ui/sweep_panel.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>

#include <exception>
#include <initializer_list>

#include "rotorstudio/loads/load_vector.hpp"
#include "rotorstudio/ui/progress_text.hpp"
#include "rotorstudio/ui/sweep_plot.hpp"
#include "rotorstudio/ui/sweep_runner.hpp"

namespace rotorstudio::ui {

namespace {

struct RangeDefaults {
  double low, high, from, to, step;  // the rotor file's range of the field, then the boxes'
};

// advance_ratio in [0, 0.6], ct_over_sigma in (0, 0.2] (the rotor file's ranges).
RangeDefaults defaultsOf(study::SweepParameter p) {
  return p == study::SweepParameter::AdvanceRatio ? RangeDefaults{0.0, 0.6, 0.1, 0.35, 0.05}
                                                  : RangeDefaults{0.001, 0.2, 0.05, 0.1, 0.01};
}

QDoubleSpinBox* rangeBox(const QString& name, QWidget* parent) {
  auto* box = new QDoubleSpinBox(parent);
  box->setObjectName(name);
  box->setLocale(QLocale::c());
  box->setDecimals(3);
  box->setSingleStep(0.01);
  box->setKeyboardTracking(false);
  return box;
}

}  // namespace

SweepPanel::SweepPanel(StudySource current_study, DesignSource hand_design, QWidget* parent)
    : QWidget(parent),
      current_study_(std::move(current_study)),
      hand_design_(std::move(hand_design)) {
  setObjectName(QStringLiteral("sweepPanel"));
  runner_ = new SweepRunner(this);

  auto* range = new QGroupBox(tr("Flight condition swept"), this);
  auto* range_row = new QHBoxLayout(range);
  parameter_ = new QComboBox(range);
  parameter_->setObjectName(QStringLiteral("sweepParameter"));
  parameter_->addItem(tr("Advance ratio \u03bc"),
                      static_cast<int>(study::SweepParameter::AdvanceRatio));
  parameter_->addItem(tr("Thrust C_T/\u03c3"),
                      static_cast<int>(study::SweepParameter::CtOverSigma));
  from_ = rangeBox(QStringLiteral("sweepFrom"), range);
  to_ = rangeBox(QStringLiteral("sweepTo"), range);
  step_ = rangeBox(QStringLiteral("sweepStep"), range);
  count_ = new QLabel(range);
  count_->setObjectName(QStringLiteral("sweepPointCount"));
  range_row->addWidget(parameter_);
  range_row->addWidget(new QLabel(tr("from"), range));
  range_row->addWidget(from_);
  range_row->addWidget(new QLabel(tr("to"), range));
  range_row->addWidget(to_);
  range_row->addWidget(new QLabel(tr("step"), range));
  range_row->addWidget(step_);
  range_row->addWidget(count_);
  range_row->addStretch(1);

  auto* choices =
      new QGroupBox(tr("Designs (on the rotor and model a Run would use) and loads"), this);
  auto* rows = new QVBoxLayout(choices);
  auto* design_row = new QHBoxLayout;
  auto* load_row = new QHBoxLayout;
  rows->addLayout(design_row);
  rows->addLayout(load_row);
  const std::array<QString, 3> design_names = {tr("Baseline"), tr("Run's best"),
                                               tr("Explore's hand design")};
  design_row->addWidget(new QLabel(tr("Designs"), choices));
  for (std::size_t k = 0; k < designs_.size(); ++k) {
    designs_[k] = new QCheckBox(design_names[k], choices);
    designs_[k]->setChecked(k != kHandDesign);
    design_row->addWidget(designs_[k]);
  }
  design_row->addStretch(1);
  designs_[kBaseline]->setObjectName(QStringLiteral("sweepBaseline"));
  designs_[kRunBest]->setObjectName(QStringLiteral("sweepRunBest"));
  designs_[kHandDesign]->setObjectName(QStringLiteral("sweepHandDesign"));
  designs_[kRunBest]->setToolTip(tr("The best design of the run selected in the runs list"));
  designs_[kHandDesign]->setToolTip(tr("The design set by hand in the Explore tab"));
  load_row->addWidget(new QLabel(tr("4/rev loads shown"), choices));
  for (std::size_t l = 0; l < loads_.size(); ++l) {
    loads_[l] = new QCheckBox(QString::fromLatin1(loads::kLoadNames[l]), choices);
    loads_[l]->setObjectName(QStringLiteral("sweepLoad") +
                             QString::fromLatin1(loads::kLoadNames[l]));
    loads_[l]->setChecked(true);
    load_row->addWidget(loads_[l]);
  }
  load_row->addStretch(1);

  run_ = new QPushButton(tr("Run the sweep"), this);
  run_->setObjectName(QStringLiteral("runSweepButton"));
  run_->setToolTip(tr("Each point warm-started from the one before, as rotorstudio-cli sweep"));
  cancel_ = new QPushButton(tr("Cancel"), this);
  cancel_->setObjectName(QStringLiteral("cancelSweepButton"));
  progress_ = new QProgressBar(this);
  progress_->setObjectName(QStringLiteral("sweepProgress"));
  progress_->setFormat(QStringLiteral("%v / %m"));
  progress_->setRange(0, 1);
  progress_->setValue(0);
  progress_text_ = new QLabel(this);
  progress_text_->setObjectName(QStringLiteral("sweepProgressText"));
  auto* actions = new QHBoxLayout;
  actions->addWidget(run_);
  actions->addWidget(cancel_);
  actions->addWidget(progress_, 1);
  actions->addWidget(progress_text_, 1);

  message_ = new QLabel(this);
  message_->setObjectName(QStringLiteral("sweepMessage"));
  message_->setWordWrap(true);
  message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  plot_ = new SweepPlot(this);
  failed_ = new QLabel(this);
  failed_->setObjectName(QStringLiteral("sweepFailedPoints"));
  failed_->setWordWrap(true);
  failed_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  failed_->setStyleSheet(QStringLiteral("color: #b00020;"));

  auto* layout = new QVBoxLayout(this);
  layout->addWidget(range);
  layout->addWidget(choices);
  layout->addLayout(actions);
  layout->addWidget(message_);
  layout->addWidget(plot_, 1);
  layout->addWidget(failed_);

  resetRange();
  connect(parameter_, &QComboBox::currentIndexChanged, this, [this] { resetRange(); });
  for (QDoubleSpinBox* box : {from_, to_, step_})
    connect(box, &QDoubleSpinBox::valueChanged, this, [this] { updatePointCount(); });
  for (QCheckBox* box : loads_) {
    connect(box, &QCheckBox::toggled, this, [this] {
      std::array<bool, 6> shown{};
      for (std::size_t l = 0; l < 6; ++l)
        shown[l] = loads_[l]->isChecked();
      plot_->setShownLoads(shown);
      plot_->replotIfDirty();
    });
  }
  connect(plot_, &LivePlot::exported, this,
          [this](const QString& text) { showMessage(text, false); });
  connect(run_, &QPushButton::clicked, this, &SweepPanel::start);
  connect(cancel_, &QPushButton::clicked, this, &SweepPanel::cancel);
  connect(runner_, &SweepRunner::pointComputed, this, &SweepPanel::onPoint);
  connect(runner_, &SweepRunner::finished, this, [this](const database::SweepRecord& sweep) {
    plot_->setSweep(sweep);
    plot_->replotIfDirty();
    showFailed(sweep);
    std::size_t points = 0;
    for (const database::SweepCurveRecord& c : sweep.curves)
      points += c.points.size();
    showMessage(tr("Swept %n design(s) over %1 (%2): %3 points, %4 not converged", nullptr,
                   static_cast<int>(sweep.curves.size()))
                    .arg(sweepParameterSymbol(sweep.parameter), QString::fromStdString(sweep.model))
                    .arg(points)
                    .arg(plot_->failedPoints().size()),
                false);
    updateButtons();
    emit computed(sweep);
  });
  connect(runner_, &SweepRunner::cancelled, this, [this](const database::SweepRecord& partial) {
    plot_->setSweep(partial);
    plot_->replotIfDirty();
    showFailed(partial);
    showMessage(tr("Cancelled after %1 (not stored).").arg(progress_text_->text()), false);
    updateButtons();
  });
  connect(runner_, &SweepRunner::failed, this, [this](const QString& text) {
    showMessage(tr("The sweep failed: %1").arg(text), true);
    updateButtons();
  });
  updateButtons();
}

void SweepPanel::setRunBest(const QString& label, const model::DesignVector& best) {
  run_best_ = std::make_pair(label, best);
  designs_[kRunBest]->setText(tr("Run's best (%1)").arg(label));
  updateButtons();
}

void SweepPanel::clearRunBest() {
  run_best_.reset();
  designs_[kRunBest]->setText(tr("Run's best"));
  updateButtons();
}

void SweepPanel::setRange(study::SweepParameter parameter, double from, double to, double step) {
  const int index = parameter_->findData(static_cast<int>(parameter));
  if (index != parameter_->currentIndex())
    parameter_->setCurrentIndex(index);  // resets the range: set below
  from_->setValue(from);
  to_->setValue(to);
  step_->setValue(step);
}

void SweepPanel::resetRange() {
  const RangeDefaults d =
      defaultsOf(static_cast<study::SweepParameter>(parameter_->currentData().toInt()));
  for (QDoubleSpinBox* box : {from_, to_})
    box->setRange(d.low, d.high);
  step_->setRange(0.001, d.high);
  from_->setValue(d.from);
  to_->setValue(d.to);
  step_->setValue(d.step);
  updatePointCount();
}

std::optional<study::SweepRange> SweepPanel::range(QString* error) const {
  const auto parameter = static_cast<study::SweepParameter>(parameter_->currentData().toInt());
  const QLocale c = QLocale::c();
  const QString text =
      QStringLiteral("%1=%2:%3:%4")
          .arg(QString::fromLatin1(study::kSweepParameterNames[static_cast<int>(parameter)]),
               c.toString(from_->value(), 'g', 12), c.toString(to_->value(), 'g', 12),
               c.toString(step_->value(), 'g', 12));
  try {
    return study::parseSweepRange(text.toStdString(), "sweep range");
  } catch (const std::exception& e) {
    if (error)
      *error = QString::fromStdString(e.what());
    return std::nullopt;
  }
}

void SweepPanel::updatePointCount() {
  QString error;
  const std::optional<study::SweepRange> r = range(&error);
  count_->setText(r ? tr("%n point(s) per design", nullptr, static_cast<int>(r->values.size()))
                    : error);
  count_->setStyleSheet(r ? QString() : QStringLiteral("color: #b00020;"));
}

bool SweepPanel::start() {
  if (runner_->isBusy()) {
    showMessage(tr("A sweep is going: wait for it or cancel it."), true);
    return false;
  }
  QString error;
  const std::optional<study::StudySpec> study = current_study_(&error);
  if (!study) {
    showMessage(tr("Settings refused: %1").arg(error), true);
    return false;
  }
  const std::optional<study::SweepRange> swept = range(&error);
  if (!swept) {
    showMessage(tr("Range refused: %1").arg(error), true);
    return false;
  }
  SweepRequest request{study->rotor, *swept, {}};
  if (designs_[kBaseline]->isChecked())
    request.designs.push_back({tr("baseline"), study->baseline()});
  if (designs_[kRunBest]->isChecked() && run_best_)
    request.designs.push_back({run_best_->first, run_best_->second});
  if (designs_[kHandDesign]->isChecked())
    request.designs.push_back({tr("hand design"), hand_design_()});
  if (request.designs.empty()) {
    showMessage(tr("Choose at least one design to sweep."), true);
    return false;
  }
  requested_.clear();
  for (const NamedDesign& d : request.designs)
    requested_.emplace_back(d.label, d.design);
  live_ = {};
  live_.parameter = swept->parameter;
  live_.model = modelName(study->rotor.analysis).toStdString();
  point_seconds_ = 0.0;
  const int total = static_cast<int>(request.designs.size() * swept->values.size());
  runner_->start(request);
  progress_->setRange(0, total);
  progress_->setValue(0);
  progress_text_->setText(sweepProgressText(0, total, 0.0));
  plot_->setSubject(QString::fromStdString(live_.model));
  plot_->setSweep(live_);
  plot_->replotIfDirty();
  failed_->clear();
  showMessage(tr("Sweeping %n design(s) in the background...", nullptr,
                 static_cast<int>(request.designs.size())),
              false);
  updateButtons();
  emit started();
  return true;
}

void SweepPanel::onPoint(int curve, const database::SweepPointRecord& point, int done, int total) {
  while (live_.curves.size() <= static_cast<std::size_t>(curve)) {
    const auto& [label, design] = requested_.at(live_.curves.size());
    live_.curves.push_back({label.toStdString(), design, {}});
  }
  live_.curves[static_cast<std::size_t>(curve)].points.push_back(point);
  point_seconds_ += point.wall_ms / 1000.0;
  progress_->setValue(done);
  progress_text_->setText(sweepProgressText(done, total, point_seconds_ / done));
  plot_->setSweep(live_);
  plot_->replotIfDirty();  // a point every fraction of a second at most: no refresher needed
}

void SweepPanel::cancel() {
  runner_->cancel();
}

void SweepPanel::showSweep(const database::SweepRecord& sweep, const QString& note) {
  plot_->setSubject(QString::fromStdString(sweep.model));
  plot_->setSweep(sweep);
  plot_->replotIfDirty();
  // The boxes as the sweep was asked: its first design's first, last and second point.
  const std::vector<database::SweepPointRecord>* points =
      sweep.curves.empty() ? nullptr : &sweep.curves.front().points;
  if (points && points->size() >= 2) {
    setRange(sweep.parameter, points->front().value, points->back().value,
             (*points)[1].value - points->front().value);
  } else {
    parameter_->setCurrentIndex(parameter_->findData(static_cast<int>(sweep.parameter)));
  }
  showFailed(sweep);
  showMessage(note, false);
}

void SweepPanel::clearSweep() {
  plot_->clear();
  plot_->replotIfDirty();
  failed_->clear();
  showMessage(QString(), false);
}

void SweepPanel::showFailed(const database::SweepRecord& sweep) {
  QStringList lines;
  for (const database::SweepCurveRecord& c : sweep.curves) {
    for (const database::SweepPointRecord& p : c.points) {
      if (!p.converged) {
        lines << tr("Not converged: %1 at %2 %3: %4")
                     .arg(QString::fromStdString(c.label), sweepParameterSymbol(sweep.parameter),
                          csvNumber(p.value), QString::fromStdString(p.failure));
      }
    }
  }
  failed_->setText(lines.join(QLatin1Char('\n')));
}

void SweepPanel::showMessage(const QString& text, bool error) {
  message_->setText(text);
  message_->setStyleSheet(error ? QStringLiteral("color: #b00020;") : QString());
  if (error)
    emit errorShown(text);
}

QString SweepPanel::message() const {
  return message_->text();
}

QString SweepPanel::progressText() const {
  return progress_text_->text();
}

QString SweepPanel::failedText() const {
  return failed_->text();
}

void SweepPanel::updateButtons() {
  const bool busy = runner_->isBusy();
  run_->setEnabled(!busy);
  cancel_->setEnabled(busy);
  designs_[kRunBest]->setEnabled(run_best_.has_value());
  for (QWidget* w : std::initializer_list<QWidget*>{parameter_, from_, to_, step_})
    w->setEnabled(!busy);
}

}  // namespace rotorstudio::ui
