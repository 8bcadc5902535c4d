#pragma once
// FrontPlot: a pareto run's front on the Plots tab (docs/optimizers.md): the first two objectives
// of the study's pareto objective (each over the baseline's value, so the baseline, marked, is at
// (1, 1)), the latest generation's front highlighted over the fronts of the earlier generations.
// A live run's fronts are appended as generations arrive (a replayed generation replaces the one
// shown and those after it) or a stored run's set at once. A click on a point of the latest
// front emits designChosen with its design (the window opens it in the Explore tab).
#include <QMetaType>
#include <QString>

#include <optional>
#include <vector>

#include "rotorstudio/study/study_runner.hpp"
#include "rotorstudio/study/study_spec.hpp"
#include "rotorstudio/ui/live_plot.hpp"

class QwtPlotCurve;
class QwtPlotMarker;

namespace rotorstudio::ui {

// One generation's front.
struct GenerationFront {
  int generation = 0;
  std::vector<study::FrontPoint> points;
};

class FrontPlot : public LivePlot {
  Q_OBJECT

 public:
  explicit FrontPlot(QWidget* parent = nullptr);

  // The axes' objectives: the first two names of `objective`'s pareto objectives.
  void setObjectives(const study::ObjectiveSpec& objective);
  void clear();
  void append(GenerationFront front);
  void setHistory(std::vector<GenerationFront> fronts);

  const std::vector<GenerationFront>& fronts() const { return fronts_; }
  const QwtPlotCurve* latestCurve() const { return latest_; }
  const QwtPlotCurve* earlierCurve() const { return earlier_; }
  // The latest front's point whose symbol is within 8 pixels of `canvas_position` (the
  // nearest), if any.
  std::optional<std::size_t> pointAt(const QPoint& canvas_position) const;

  QString csv() const override;

 signals:
  void designChosen(const rotorstudio::model::DesignVector& design);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void updateCurves();

  std::vector<GenerationFront> fronts_;
  std::vector<QString> names_;  // the objectives' names, as the CSV's header has them
  QwtPlotCurve* earlier_ = nullptr;
  QwtPlotCurve* latest_ = nullptr;
  QwtPlotMarker* baseline_ = nullptr;
};

}  // namespace rotorstudio::ui

Q_DECLARE_METATYPE(rotorstudio::model::DesignVector)
