#pragma once
// DesignPlot: the best design of each generation, each variable over its baseline value
// (EIy / EIy_b, ..., mass / mass_b; 1 is the baseline), a live run's appended as generations
// arrive or a stored run's history. A line at 1 marks the baseline.
#include <array>
#include <vector>

#include "rotorstudio/ui/generation_plot.hpp"

class QwtPlotCurve;
class QwtPlotMarker;

namespace rotorstudio::ui {

struct DesignPoint {
  int generation = 0;
  std::array<double, 4> ratio{};  // design / baseline, EIy, EIz, GJ, mass
};

// The point of `design` against `baseline` (both EIy, EIz, GJ, mass; baseline values positive).
DesignPoint designPoint(int generation, const std::array<double, 4>& design,
                        const std::array<double, 4>& baseline);

class DesignPlot : public GenerationPlot<DesignPoint> {
  Q_OBJECT

 public:
  explicit DesignPlot(QWidget* parent = nullptr);

  const QwtPlotCurve* curve(std::size_t variable) const { return curves_.at(variable); }

  QString csv() const override;

 private:
  void updateCurves() override;

  std::array<QwtPlotCurve*, 4> curves_{};
  QwtPlotMarker* one_ = nullptr;  // the line at 1 (the baseline)
};

}  // namespace rotorstudio::ui
