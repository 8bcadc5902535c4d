#pragma once
// ConvergencePlot: the GA's best and mean objective per generation (a live run's, appended as
// generations arrive, or a stored run's history). Non-finite values (a generation where nothing
// converged) are left out of the curves but kept in the CSV.
#include <vector>

#include "rotorstudio/ui/generation_plot.hpp"

class QwtPlotCurve;

namespace rotorstudio::ui {

struct ConvergencePoint {
  int generation = 0;
  double best = 0.0, mean = 0.0;
};

class ConvergencePlot : public GenerationPlot<ConvergencePoint> {
  Q_OBJECT

 public:
  explicit ConvergencePlot(QWidget* parent = nullptr);

  const QwtPlotCurve* bestCurve() const { return best_; }
  const QwtPlotCurve* meanCurve() const { return mean_; }

  QString csv() const override;

 private:
  void updateCurves() override;

  QwtPlotCurve* best_ = nullptr;
  QwtPlotCurve* mean_ = nullptr;
};

}  // namespace rotorstudio::ui
