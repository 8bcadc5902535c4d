#pragma once
// SweepPanel: the Sweep tab. The 4/rev hub loads of chosen designs (the baseline, the best of the
// run shown, Explore's hand design) over a range of advance ratio or CT/sigma (FROM, TO, STEP as
// `rotorstudio-cli sweep --param` takes them, checked by study::parseSweepRange), each design on
// the rotor and model a Run would use (the settings on the left with the edited rotor), computed
// in the background by a SweepRunner with its progress (points done of all, the time left from
// the measured point times) and Cancel. The SweepPlot draws the curves as the points come, the
// loads shown chosen by six check boxes; the points that did not converge are listed under it.
// A finished sweep is announced (computed) for the window to store in the session; a sweep read
// from a session is shown with showSweep.
#include <QString>
#include <QWidget>

#include <array>
#include <functional>
#include <optional>
#include <utility>
#include <vector>

#include "rotorstudio/database/sweep_record.hpp"
#include "rotorstudio/study/study_spec.hpp"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;

namespace rotorstudio::ui {

class SweepPlot;
class SweepRunner;

class SweepPanel : public QWidget {
  Q_OBJECT

 public:
  // The study a Run would start now, or nullopt with the reason in `error` (which may be null).
  using StudySource = std::function<std::optional<study::StudySpec>(QString* error)>;
  // Explore's hand design.
  using DesignSource = std::function<model::DesignVector()>;
  enum DesignChoice { kBaseline = 0, kRunBest = 1, kHandDesign = 2 };

  SweepPanel(StudySource current_study, DesignSource hand_design, QWidget* parent = nullptr);

  // The best design of the run the window shows ("best of run 2"); clearRunBest: none.
  void setRunBest(const QString& label, const model::DesignVector& best);
  void clearRunBest();
  // Sets the swept parameter and its range (the boxes).
  void setRange(study::SweepParameter parameter, double from, double to, double step);

  // Starts the sweep; returns false, with the reason shown, when it cannot start.
  bool start();
  void cancel();
  // A stored sweep (its loads, its failed points), with `note` as the message; clearSweep: none.
  void showSweep(const database::SweepRecord& sweep, const QString& note);
  void clearSweep();

  void showMessage(const QString& text, bool error);
  QString message() const;
  QString progressText() const;
  QString failedText() const;

  SweepRunner* runner() const { return runner_; }
  SweepPlot* plot() const { return plot_; }
  QComboBox* parameterBox() const { return parameter_; }
  QCheckBox* designBox(DesignChoice k) const { return designs_.at(static_cast<std::size_t>(k)); }
  QCheckBox* loadBox(std::size_t load) const { return loads_.at(load); }
  QProgressBar* progressBar() const { return progress_; }
  QPushButton* runButton() const { return run_; }
  QPushButton* cancelButton() const { return cancel_; }

 signals:
  // A sweep started (start() returned true).
  void started();
  // A sweep ran to its end (every point, converged or not).
  void computed(const rotorstudio::database::SweepRecord& sweep);
  // An error the panel shows, for the window to show too.
  void errorShown(const QString& message);

 private:
  // The range in the boxes, or nullopt with the reason in `error`.
  std::optional<study::SweepRange> range(QString* error) const;
  void resetRange();
  void updatePointCount();
  void updateButtons();
  void showFailed(const database::SweepRecord& sweep);
  void onPoint(int curve, const database::SweepPointRecord& point, int done, int total);

  StudySource current_study_;
  DesignSource hand_design_;
  std::optional<std::pair<QString, model::DesignVector>> run_best_;
  std::vector<std::pair<QString, model::DesignVector>> requested_;  // the curves of the sweep
  database::SweepRecord live_;  // the sweep going, as its points come
  double point_seconds_ = 0.0;  // the sum of the measured times of live_'s points
  SweepRunner* runner_ = nullptr;
  SweepPlot* plot_ = nullptr;
  QComboBox* parameter_ = nullptr;
  QDoubleSpinBox* from_ = nullptr;
  QDoubleSpinBox* to_ = nullptr;
  QDoubleSpinBox* step_ = nullptr;
  QLabel* count_ = nullptr;
  std::array<QCheckBox*, 3> designs_{};
  std::array<QCheckBox*, 6> loads_{};
  QPushButton* run_ = nullptr;
  QPushButton* cancel_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* progress_text_ = nullptr;
  QLabel* message_ = nullptr;
  QLabel* failed_ = nullptr;
};

}  // namespace rotorstudio::ui
