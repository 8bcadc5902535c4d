#include "rotorstudio/ui/settings_panel.hpp"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QSpinBox>
#include <QTabWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <limits>

#include "rotorstudio/input_error.hpp"
#include "rotorstudio/loads/load_vector.hpp"
#include "rotorstudio/ui/choice_box.hpp"
#include "rotorstudio/ui/conditions_editor.hpp"
#include "rotorstudio/ui/constraints_editor.hpp"
#include "rotorstudio/ui/variable_editor.hpp"

namespace rotorstudio::ui {

namespace {

QSpinBox* intBox(int low, int high, QWidget* parent, const QString& name) {
  auto* box = new QSpinBox(parent);
  box->setLocale(QLocale::c());
  box->setRange(low, high);
  box->setObjectName(name);
  box->setKeyboardTracking(false);
  return box;
}

}  // namespace

SettingsPanel::SettingsPanel(const study::StudySpec& study, QWidget* parent)
    : QWidget(parent), base_(study) {
  setObjectName(QStringLiteral("settingsPanel"));
  auto* ga = new QGroupBox(tr("Optimizer and model"), this);
  auto* form = new QFormLayout(ga);
  optimizer_ = choiceBox(optimizerChoices(), ga, QStringLiteral("optimizer"));
  const std::array<QString, 3> optimizer_tips = {
      tr("the paper's real-coded hybrid GA (what the reproduction runs)"),
      tr("CMA-ES (pagmo2): the one to use to find the optimum (docs/optimizers.md)"),
      tr("self-adaptive differential evolution (pagmo2)")};
  for (std::size_t k = 0; k < optimizer_tips.size(); ++k)
    optimizer_->setItemData(static_cast<int>(k), optimizer_tips[k], Qt::ToolTipRole);
  connect(optimizer_, &QComboBox::currentIndexChanged, this, [this] { keepBudget(); });
  population_ = intBox(2, 10000, ga, QStringLiteral("population"));
  generations_ = intBox(0, 100000, ga, QStringLiteral("generations"));
  seed_ = intBox(0, std::numeric_limits<int>::max(), ga, QStringLiteral("seed"));
  threads_ = intBox(1, 256, ga, QStringLiteral("threads"));
  budget_iterations_ = intBox(1, 1000000, ga, QStringLiteral("budgetIterations"));
  budget_iterations_->setSuffix(tr(" iterations"));
  budget_iterations_->setToolTip(
      tr("A candidate whose response solves take more finite-element-in-time iterations than "
         "this is a failed candidate (the run goes on)"));
  budget_seconds_ = new QDoubleSpinBox(ga);
  budget_seconds_->setObjectName(QStringLiteral("budgetSeconds"));
  budget_seconds_->setLocale(QLocale::c());
  budget_seconds_->setRange(0.0, 3600.0);
  budget_seconds_->setDecimals(1);
  budget_seconds_->setSuffix(tr(" s"));
  budget_seconds_->setSpecialValueText(tr("no limit"));
  budget_seconds_->setKeyboardTracking(false);
  budget_seconds_->setToolTip(
      tr("Wall-clock time after which a candidate is a failed candidate (0: no limit)"));
  objective_ = choiceBox(objectiveChoices(), ga, QStringLiteral("objective"));
  objective_->setItemData(static_cast<int>(study::ObjectiveKind::Weighted),
                          tr("sum of the six 4/rev loads relative to the baseline, each with "
                             "its weight"),
                          Qt::ToolTipRole);
  inflow_ = choiceBox(inflowChoices(), ga, QStringLiteral("inflow"));
  inflow_->setItemData(static_cast<int>(model::InflowKind::FreeWake),
                       tr("free vortex wake coupled with the trim: about 2 s per evaluation, and "
                          "designs far from the baseline may not converge (docs/free_wake.md)"),
                       Qt::ToolTipRole);
  aerodynamics_ = choiceBox(aerodynamicsChoices(), ga, QStringLiteral("aerodynamics"));
  form->addRow(tr("Optimizer"), optimizer_);
  form->addRow(tr("Population"), population_);
  form->addRow(tr("Generations"), generations_);
  form->addRow(tr("Seed"), seed_);
  form->addRow(tr("Threads"), threads_);
  form->addRow(tr("Candidate budget"), budget_iterations_);
  form->addRow(tr("Candidate time limit"), budget_seconds_);
  form->addRow(tr("Objective"), objective_);
  form->addRow(tr("Inflow"), inflow_);
  form->addRow(tr("Aerodynamics"), aerodynamics_);

  weights_group_ = buildWeights();
  connect(objective_, &QComboBox::currentIndexChanged, this, [this] {
    enableWeights();
    check();
  });

  auto* design = new QGroupBox(tr("Design variables (absolute bounds)"), this);
  auto* grid = new QGridLayout(design);
  grid->addWidget(new QLabel(tr("active"), design), 0, 0);
  grid->addWidget(new QLabel(tr("lower"), design), 0, 1);
  grid->addWidget(new QLabel(tr("upper"), design), 0, 2);
  const std::array<double, 4> baseline = study.baseline().asArray();
  for (std::size_t k = 0; k < 4; ++k) {
    variables_[k] = new VariableEditor(QString::fromLatin1(model::kDesignVariableNames[k]),
                                       baseline[k], grid, static_cast<int>(k) + 1, design);
    connect(variables_[k], &VariableEditor::changed, this, &SettingsPanel::check);
  }
  paper_bounds_ = new QPushButton(tr("Paper bounds"), design);
  paper_bounds_->setObjectName(QStringLiteral("paperBounds"));
  paper_bounds_->setToolTip(
      tr("All four active, within +-30 % (EIy, EIz, GJ) and +-20 % (mass) "
         "of the rotor's baseline"));
  grid->addWidget(paper_bounds_, 5, 0, 1, 3);
  connect(paper_bounds_, &QPushButton::clicked, this, [this] { usePaperBounds(); });

  conditions_ = new ConditionsEditor(this);
  connect(conditions_, &ConditionsEditor::changed, this, &SettingsPanel::check);
  constraints_ = new ConstraintsEditor(this);
  connect(constraints_, &ConstraintsEditor::changed, this, &SettingsPanel::check);

  message_ = new QLabel(this);
  message_->setObjectName(QStringLiteral("settingsMessage"));
  message_->setWordWrap(true);
  message_->setStyleSheet(QStringLiteral("color: #b00020;"));
  message_->hide();

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(ga);
  layout->addWidget(weights_group_);
  // The design space, the flight conditions and the constraints share one place, a page each.
  pages_ = new QTabWidget(this);
  pages_->setObjectName(QStringLiteral("studyPages"));
  pages_->addTab(design, tr("Design variables"));
  pages_->addTab(conditions_, QString());
  pages_->addTab(constraints_, QString());
  layout->addWidget(pages_);
  layout->addWidget(message_);
  setStudy(study);
}

void SettingsPanel::setStudy(const study::StudySpec& study) {
  base_ = study;
  {
    const QSignalBlocker block(optimizer_);
    selectChoice(optimizer_, static_cast<int>(study.optimizer));
  }
  shown_optimizer_ = study.optimizer;
  population_->setValue(study.ga.population);
  generations_->setValue(study.ga.generations);
  seed_->setValue(static_cast<int>(std::min<std::uint64_t>(
      study.ga.seed, static_cast<std::uint64_t>(std::numeric_limits<int>::max()))));
  threads_->setValue(study.threads);
  budget_iterations_->setValue(study.budget.response_iterations);
  budget_seconds_->setValue(study.budget.wall_s);
  for (std::size_t i = 0; i < weights_.size(); ++i) {
    const QSignalBlocker block(weights_[i]);
    weights_[i]->setValue(study.objective.weights[i]);
  }
  selectChoice(objective_, static_cast<int>(study.objective.kind));
  enableWeights();
  selectChoice(inflow_, static_cast<int>(study.rotor.analysis.inflow));
  selectChoice(aerodynamics_, static_cast<int>(study.rotor.analysis.aerodynamics));
  for (std::size_t k = 0; k < 4; ++k)
    variables_[k]->setSpec(study.variables[k]);
  constraints_->setConstraints(study.constraints);
  conditions_->setConditions(
      study.conditions, study.combine,
      {study.rotor.flight.advance_ratio, study.rotor.flight.ct_over_sigma, 1.0});
  check();
}

void SettingsPanel::setRotor(const model::RotorSpec& rotor) {
  base_.rotor = rotor;
}

std::optional<study::StudySpec> SettingsPanel::study(QString* error) const {
  const QString refused = problem();
  if (!refused.isEmpty()) {
    if (error)
      *error = refused;
    return std::nullopt;
  }
  study::StudySpec s = base_;
  s.optimizer = selectedChoice<optim::OptimizerKind>(optimizer_);
  s.ga.population = population_->value();
  s.ga.generations = generations_->value();
  s.ga.seed = static_cast<std::uint64_t>(seed_->value());
  s.threads = threads_->value();
  s.budget.response_iterations = budget_iterations_->value();
  s.budget.wall_s = budget_seconds_->value();
  s.ga.elitism = std::min(s.ga.elitism, s.ga.population - 1);
  s.ga.tournament_size = std::min(s.ga.tournament_size, s.ga.population);
  s.objective.kind = selectedChoice<study::ObjectiveKind>(objective_);
  for (std::size_t i = 0; i < weights_.size(); ++i)
    s.objective.weights[i] = weights_[i]->value();
  s.rotor.analysis.inflow = selectedChoice<model::InflowKind>(inflow_);
  s.rotor.analysis.aerodynamics = selectedChoice<model::Aerodynamics>(aerodynamics_);
  for (std::size_t k = 0; k < 4; ++k)
    s.variables[k] = variables_[k]->spec();
  s.constraints = constraints_->constraints();
  s.conditions = conditions_->conditions();
  s.combine = conditions_->combination();
  s.name = study::settingsName(s);
  try {
    study::validateStudy(s, "settings");
  } catch (const InputError& e) {
    if (error)
      *error = QString::fromStdString(e.what());
    return std::nullopt;
  }
  return s;
}

QString SettingsPanel::problem() const {
  bool any_active = false;
  for (const VariableEditor* v : variables_) {
    if (const QString p = v->problem(); !p.isEmpty())
      return p;
    any_active = any_active || v->spec().active;
  }
  if (!any_active)
    return tr("No design variable is active: check at least one.");
  if (weighted() &&
      std::all_of(weights_.begin(), weights_.end(), [](auto* w) { return w->value() == 0.0; }))
    return tr("Weighted objective: every weight is zero; give at least one load a weight.");
  try {
    study::validateConstraints(constraints_->constraints(), "settings");
  } catch (const InputError& e) {
    return QString::fromStdString(e.what());
  }
  const auto conditions = conditions_->conditions();
  if (!conditions.empty() && std::all_of(conditions.begin(), conditions.end(),
                                         [](const auto& c) { return c.weight == 0.0; }))
    return tr("Flight conditions: every weight is zero; give one condition a weight.");
  if (!conditions.empty() &&
      selectedChoice<study::ObjectiveKind>(objective_) == study::ObjectiveKind::Pareto)
    return tr("Flight conditions: a pareto objective runs at the rotor's own condition.");
  return {};
}

void SettingsPanel::setEditable(bool editable) {
  for (QWidget* w : std::initializer_list<QWidget*>{optimizer_, population_, generations_, seed_,
                                                    threads_, budget_iterations_, budget_seconds_,
                                                    objective_, inflow_, aerodynamics_})
    w->setEnabled(editable);
  for (VariableEditor* v : variables_)
    v->setEditable(editable);
  constraints_->setEditable(editable);
  conditions_->setEditable(editable);
  enableWeights();
  paper_bounds_->setEnabled(editable);
}

void SettingsPanel::usePaperBounds(bool keep_active) {
  auto bounds = study::paperBounds(model::baselineDesign(base_.rotor));
  for (std::size_t k = 0; k < 4; ++k) {
    if (keep_active)
      bounds[k].active = variables_[k]->spec().active;
    variables_[k]->setSpec(bounds[k]);
  }
  check();
}

void SettingsPanel::keepBudget() {
  study::StudySpec s = base_;
  s.optimizer = shown_optimizer_;
  s.ga.population = population_->value();
  s.ga.generations = generations_->value();
  s.ga.elitism = std::min(s.ga.elitism, s.ga.population - 1);
  shown_optimizer_ = selectedChoice<optim::OptimizerKind>(optimizer_);
  study::switchOptimizer(s, shown_optimizer_);
  generations_->setValue(s.ga.generations);
  check();
}

QGroupBox* SettingsPanel::buildWeights() {
  auto* box = new QGroupBox(tr("Weights of the 4/rev loads (weighted objective)"), this);
  auto* grid = new QGridLayout(box);
  for (std::size_t i = 0; i < weights_.size(); ++i) {
    const QString name = QString::fromLatin1(loads::kLoadNames[i]);
    auto* w = new QDoubleSpinBox(box);
    w->setLocale(QLocale::c());
    w->setRange(0.0, 100.0);
    w->setDecimals(2);
    w->setSingleStep(0.1);
    w->setKeyboardTracking(false);
    w->setObjectName(QStringLiteral("weight") + name);
    connect(w, &QDoubleSpinBox::valueChanged, this, &SettingsPanel::check);
    const int row = static_cast<int>(i / 3), column = 2 * static_cast<int>(i % 3);
    grid->addWidget(new QLabel(name, box), row, column);
    grid->addWidget(w, row, column + 1);
    weights_[i] = w;
  }
  return box;
}

void SettingsPanel::enableWeights() {
  for (QDoubleSpinBox* w : weights_)
    w->setEnabled(objective_->isEnabled() && weighted());
  weights_group_->setVisible(weighted());
}

bool SettingsPanel::weighted() const {
  return selectedChoice<study::ObjectiveKind>(objective_) == study::ObjectiveKind::Weighted;
}

void SettingsPanel::check() {
  if (variables_.back() == nullptr || pages_ == nullptr)  // still being built
    return;
  // The pages' titles say how many conditions and constraints are set.
  const std::size_t conditions = conditions_->conditions().size();
  const std::size_t constraints = study::activeConstraints(constraints_->constraints()).size();
  pages_->setTabText(
      1, conditions == 0 ? tr("Flight conditions") : tr("Flight conditions (%1)").arg(conditions));
  pages_->setTabText(
      2, constraints == 0 ? tr("Constraints") : tr("Constraints (%1)").arg(constraints));
  const QString p = problem();
  message_->setText(p);
  message_->setVisible(!p.isEmpty());
  const bool valid = p.isEmpty();
  if (valid != valid_) {
    valid_ = valid;
    emit validityChanged(valid);
  }
}

}  // namespace rotorstudio::ui
