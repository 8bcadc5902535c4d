#pragma once
// SensitivityPanel: the Explore tab's "Sensitivities" view. Its button asks for the sensitivities
// of a design (computeRequested; the Explore panel answers with start(study, design)); they are
// computed off the GUI thread (QtConcurrent: the study's baseline, then the design and its
// sixteen perturbed evaluations of study::designSensitivities, at the study's primary flight
// condition) and shown in a SensitivityTableModel, with a line saying what was computed or why
// it failed. One computation at a time; it runs to its end (a window closed meanwhile waits for
// it: about 1 s with linear inflow, 5 s with the free wake).
#include <QFutureWatcher>
#include <QString>
#include <QWidget>

#include <optional>

#include "rotorstudio/study/design_sensitivity.hpp"
#include "rotorstudio/study/study_spec.hpp"

class QLabel;
class QPushButton;
class QTableView;

namespace rotorstudio::ui {

class SensitivityTableModel;

class SensitivityPanel : public QWidget {
  Q_OBJECT

 public:
  explicit SensitivityPanel(QWidget* parent = nullptr);
  ~SensitivityPanel() override;

  // Starts computing; false, doing nothing, while a computation goes.
  bool start(const study::StudySpec& study, const model::DesignVector& design,
             const QString& label);
  bool isBusy() const { return watcher_->isRunning(); }

  QPushButton* computeButton() const { return compute_; }
  SensitivityTableModel* model() const { return model_; }
  QString message() const;

 signals:
  void computeRequested();
  void finished();
  void failed(const QString& message);

 private:
  struct Outcome {
    std::optional<study::DesignSensitivities> sensitivities;
    loads::LoadVector baseline{};
    QString error;
  };
  void onFinished();

  QPushButton* compute_ = nullptr;
  QLabel* message_ = nullptr;
  QTableView* table_ = nullptr;
  SensitivityTableModel* model_ = nullptr;
  QFutureWatcher<Outcome>* watcher_ = nullptr;
  QString label_;  // what is being computed
};

}  // namespace rotorstudio::ui
