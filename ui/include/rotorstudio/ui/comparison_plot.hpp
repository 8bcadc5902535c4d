#pragma once
// ComparisonPlot: the 4/rev hub loads of compared designs (the Explore tab's Comparison) side by
// side: one group of bars per load, one bar per design (the baseline first, in grey), each the
// load's normalised amplitude. A design that did not trim has no bars (zero height).
#include "rotorstudio/ui/design_comparison.hpp"
#include "rotorstudio/ui/live_plot.hpp"

class QwtPlotMultiBarChart;

namespace rotorstudio::ui {

class ComparisonPlot : public LivePlot {
  Q_OBJECT

 public:
  explicit ComparisonPlot(QWidget* parent = nullptr);

  void setComparison(const Comparison& comparison);
  const QwtPlotMultiBarChart* chart() const { return chart_; }

  QString csv() const override;

 private:
  Comparison comparison_;
  QwtPlotMultiBarChart* chart_ = nullptr;
};

}  // namespace rotorstudio::ui
