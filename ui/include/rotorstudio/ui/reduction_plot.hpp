#pragma once
// ReductionPlot: the six 4/rev hub-load reductions of the best design against the baseline, in
// percent (positive: less vibration), as a bar chart with the load names on the axis. Bars of
// reductions are green, bars of increases red.
#include <array>
#include <optional>

#include "rotorstudio/ui/live_plot.hpp"

class QwtPlotBarChart;
class QwtPlotMarker;

namespace rotorstudio::ui {

class ReductionPlot : public LivePlot {
  Q_OBJECT

 public:
  explicit ReductionPlot(QWidget* parent = nullptr);

  // Shows the reductions (Fx, Fy, Fz, Mx, My, Mz); clear() shows no bars.
  void setReductions(const std::array<double, 6>& percent);
  void clear();
  const std::optional<std::array<double, 6>>& reductions() const { return reductions_; }
  const QwtPlotBarChart* chart() const { return chart_; }

  QString csv() const override;

 private:
  std::optional<std::array<double, 6>> reductions_;
  QwtPlotBarChart* chart_ = nullptr;
  QwtPlotMarker* zero_ = nullptr;  // the line at 0 %, hidden while empty
};

}  // namespace rotorstudio::ui
