#pragma once
// SettingsPanel: the run settings a user edits before pressing Run: the optimizer (the paper's
// GA, CMA-ES or DE; choosing another keeps the population and sets as many generations as fit in
// the same budget of evaluations, study::switchOptimizer), population, generations, seed and
// threads, the objective (Euclidean, min-max, or weighted with one weight per 4/rev
// load, the weights shown and editable only for it), the inflow and aerodynamic models and the four
// design variables (VariableEditor), which "Paper bounds" sets to +-30 % (stiffnesses) and +-20 %
// (mass) of the rotor's baseline (study::paperBounds), the flight conditions of the objective
// (ConditionsEditor) and the design constraints (ConstraintsEditor). It edits a copy of a study
// (setStudy); everything it does not show (GA rates and operators, the Euclidean objective's
// settings) is kept from that study. The rotor is the one setRotor last gave (the rotor editor's),
// with the panel's inflow and aerodynamics.
//
// Invalid settings (a lower bound above its upper bound, no active variable, all weights zero)
// are refused: the message label shows why and validityChanged(false) is emitted, so the window
// can disable Run.
#include <QString>
#include <QWidget>

#include <array>
#include <optional>

#include "rotorstudio/study/study_spec.hpp"

class QComboBox;
class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QPushButton;
class QSpinBox;
class QTabWidget;

namespace rotorstudio::ui {

class ConditionsEditor;
class ConstraintsEditor;
class VariableEditor;

class SettingsPanel : public QWidget {
  Q_OBJECT

 public:
  explicit SettingsPanel(const study::StudySpec& study, QWidget* parent = nullptr);

  // Shows `study` (for example the study of an opened session) and keeps it as the base.
  void setStudy(const study::StudySpec& study);
  // The rotor the study runs (its analysis inflow and aerodynamics are the panel's choices).
  void setRotor(const model::RotorSpec& rotor);
  // The study as edited, or nullopt with `error` set (the refused bound, or what
  // study::validateStudy reports).
  std::optional<study::StudySpec> study(QString* error = nullptr) const;
  // Empty when the settings can run, otherwise the message the panel shows.
  QString problem() const;
  // Locks the settings while a run is going.
  void setEditable(bool editable);
  // Sets the paper's bounds about the current rotor's baseline, every variable active (the
  // button) or with its active flag kept (after a rotor import).
  void usePaperBounds(bool keep_active = false);

  QComboBox* optimizerBox() const { return optimizer_; }
  QSpinBox* populationBox() const { return population_; }
  QSpinBox* generationsBox() const { return generations_; }
  QSpinBox* seedBox() const { return seed_; }
  QSpinBox* threadsBox() const { return threads_; }
  // The study's budget per candidate (StudySpec::budget): response iterations, and seconds (0:
  // no limit).
  QSpinBox* budgetIterationsBox() const { return budget_iterations_; }
  QDoubleSpinBox* budgetSecondsBox() const { return budget_seconds_; }
  QComboBox* objectiveBox() const { return objective_; }
  QComboBox* inflowBox() const { return inflow_; }
  QComboBox* aerodynamicsBox() const { return aerodynamics_; }
  QDoubleSpinBox* weightBox(std::size_t load) const { return weights_.at(load); }
  QPushButton* paperBoundsButton() const { return paper_bounds_; }
  VariableEditor* variable(std::size_t k) const { return variables_.at(k); }
  ConstraintsEditor* constraintsEditor() const { return constraints_; }
  ConditionsEditor* conditionsEditor() const { return conditions_; }
  // Its pages: design variables, flight conditions ("Flight conditions (3)" when three are
  // set), constraints ("Constraints (2)").
  QTabWidget* pages() const { return pages_; }
  QLabel* messageLabel() const { return message_; }

 signals:
  void validityChanged(bool valid);

 private:
  void check();
  // After the optimizer box changed: the generations that keep the evaluation budget.
  void keepBudget();
  QGroupBox* buildWeights();
  bool weighted() const;
  // The weights can be edited while the panel is editable and the objective is weighted.
  void enableWeights();

  study::StudySpec base_;
  QComboBox* optimizer_ = nullptr;
  optim::OptimizerKind shown_optimizer_ = optim::OptimizerKind::PaperGa;  // before a change
  QSpinBox* population_ = nullptr;
  QSpinBox* generations_ = nullptr;
  QSpinBox* seed_ = nullptr;
  QSpinBox* threads_ = nullptr;
  QSpinBox* budget_iterations_ = nullptr;
  QDoubleSpinBox* budget_seconds_ = nullptr;
  QComboBox* objective_ = nullptr;
  QComboBox* inflow_ = nullptr;
  QComboBox* aerodynamics_ = nullptr;
  std::array<QDoubleSpinBox*, 6> weights_{};
  QGroupBox* weights_group_ = nullptr;  // shown for the weighted objective only
  QPushButton* paper_bounds_ = nullptr;
  std::array<VariableEditor*, 4> variables_{};
  QTabWidget* pages_ = nullptr;  // design variables, flight conditions, constraints
  ConditionsEditor* conditions_ = nullptr;
  ConstraintsEditor* constraints_ = nullptr;
  QLabel* message_ = nullptr;
  bool valid_ = true;
};

}  // namespace rotorstudio::ui
