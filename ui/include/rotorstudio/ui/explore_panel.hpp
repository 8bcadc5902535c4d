#pragma once
// ExplorePanel: the Explore tab. A design set by hand (four spin boxes, EIy, EIz, GJ, mass in
// model units; "Baseline" and "Run's best" fill them) is evaluated in the background
// (DesignEvaluator) with the settings and rotor a Run would use and the inflow chosen here, side
// by side with the baseline and the best design of the run shown in the window (six 4/rev
// loads, objective, trim: ComparisonTableModel and ComparisonPlot). "Cross-evaluate" is the paper's
// check of a result with another inflow model in one action: the run's best design and the baseline
// of the run's own study, both with the inflow chosen here. Below, in tabs: the 4/rev loads
// (ComparisonPlot) and the airloads of the last design evaluated (the hand design, or the run's
// best when cross-evaluated): spanwise at a chosen azimuth and the inflow over the disk; and its
// free wake's tip vortices from above and from the side (TipVortexPlot; after a free-wake
// evaluation only, otherwise they say why they are empty); and the hand design's sensitivities
// (SensitivityPanel: elasticities of each 4/rev load and objective to each variable). Errors
// (settings refused, a baseline that does not trim) are shown in the panel; Cancel skips the
// evaluations not yet started.
#include <QString>
#include <QWidget>

#include <array>
#include <functional>
#include <optional>

#include "rotorstudio/study/study_spec.hpp"
#include "rotorstudio/ui/design_comparison.hpp"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QTabWidget;

namespace rotorstudio::ui {

class ComparisonPlot;
class ComparisonTableModel;
class InflowDiskMap;
class SpanwiseAirloadsPlot;
class TipVortexPlot;
class DesignEvaluator;
class SensitivityPanel;

class ExplorePanel : public QWidget {
  Q_OBJECT

 public:
  // The study a Run would start now, or nullopt with the reason in `error` (which may be null).
  using StudySource = std::function<std::optional<study::StudySpec>(QString* error)>;

  explicit ExplorePanel(StudySource current_study, QWidget* parent = nullptr);

  // The best design of the run the window shows, with the study it ran (run_id 0: a run kept in
  // memory); clearRunBest: none.
  void setRunBest(long long run_id, const model::DesignVector& best, const study::StudySpec& run);
  void clearRunBest();
  void setHandDesign(const model::DesignVector& x);
  model::DesignVector handDesign() const;

  // Start a comparison; return false, with the reason shown, when it cannot start.
  bool evaluate();
  bool crossEvaluate();
  // The hand design's sensitivities with the settings a Run would use and this tab's inflow.
  bool computeSensitivities();
  void cancel();
  // Shows a comparison's results (what a finished evaluation does).
  void showComparison(const Comparison& comparison);

  QString message() const;
  QComboBox* inflowBox() const { return inflow_; }
  QDoubleSpinBox* handBox(std::size_t k) const { return hand_.at(k); }
  QPushButton* evaluateButton() const { return evaluate_; }
  QPushButton* crossEvaluateButton() const { return cross_; }
  QPushButton* cancelButton() const { return cancel_; }
  DesignEvaluator* evaluator() const { return evaluator_; }
  ComparisonTableModel* model() const { return model_; }
  ComparisonPlot* plot() const { return plot_; }
  SpanwiseAirloadsPlot* spanwisePlot() const { return spanwise_; }
  InflowDiskMap* diskMap() const { return disk_; }
  QDoubleSpinBox* airloadsAzimuth() const { return azimuth_; }
  QTabWidget* views() const { return views_; }
  TipVortexPlot* tipVortexTopView() const { return wake_top_; }
  TipVortexPlot* tipVortexSideView() const { return wake_side_; }
  SensitivityPanel* sensitivityPanel() const { return sensitivity_; }

 signals:
  // An error the panel shows (an evaluation that failed, settings refused), for the window to
  // show too: an evaluation may end while another tab is in front.
  void errorShown(const QString& message);

 private:
  // The study a Run would start, with this tab's inflow; nullopt, with the reason shown, when the
  // settings are refused.
  std::optional<study::StudySpec> studyWithChosenInflow();
  struct RunBest {
    QString label;  // "best of run N"
    model::DesignVector design;
    study::StudySpec study;
  };
  bool startComparison(study::StudySpec study, std::vector<NamedDesign> designs,
                       const QString& what);
  model::InflowKind chosenInflow() const;
  void showMessage(const QString& text, bool error);
  void updateButtons();

  StudySource current_study_;
  std::optional<RunBest> run_best_;
  std::array<QDoubleSpinBox*, 4> hand_{};
  QComboBox* inflow_ = nullptr;
  QPushButton* baseline_ = nullptr;
  QPushButton* take_best_ = nullptr;
  QPushButton* evaluate_ = nullptr;
  QPushButton* cross_ = nullptr;
  QPushButton* cancel_ = nullptr;
  QLabel* message_ = nullptr;
  DesignEvaluator* evaluator_ = nullptr;
  ComparisonTableModel* model_ = nullptr;
  ComparisonPlot* plot_ = nullptr;
  QTabWidget* views_ = nullptr;
  QDoubleSpinBox* azimuth_ = nullptr;
  SpanwiseAirloadsPlot* spanwise_ = nullptr;
  InflowDiskMap* disk_ = nullptr;
  TipVortexPlot* wake_top_ = nullptr;
  TipVortexPlot* wake_side_ = nullptr;
  SensitivityPanel* sensitivity_ = nullptr;
};

}  // namespace rotorstudio::ui
