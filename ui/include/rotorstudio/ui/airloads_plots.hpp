#pragma once
// The sectional airloads of one evaluated design (Explore tab, "Airloads"), for comparison with
// rotor test data (the same data as `rotorstudio-cli evaluate --airloads`):
// - SpanwiseAirloadsPlot: at one azimuth, the section lift M^2 c_l (the lift per unit span over
//   (1/2) rho a^2 c, with a the speed of sound: how rotor tests report section loads) and the
//   total inflow lambda (Omega R) against r/R;
// - InflowDiskMap: the total inflow lambda over the disk seen from above, the advancing side
//   (psi = 90 deg) on the right and the nose (psi = 180 deg) at the top.
// Both show nothing until airloads are set, and say so.
#include <vector>

#include "rotorstudio/aeroelastic/rotor_evaluation.hpp"
#include "rotorstudio/ui/live_plot.hpp"

class QwtPlotCurve;
class QwtPlotSpectrogram;

namespace rotorstudio::ui {

// The airloads of a design with the azimuths they were computed at (Evaluation::psi, radians).
struct DesignAirloads {
  QString label;  // the design's name, for the titles
  aeroelastic::SectionalAirloads airloads;
  std::vector<double> psi;
  bool empty() const { return airloads.empty() || psi.empty(); }
};

class SpanwiseAirloadsPlot : public LivePlot {
  Q_OBJECT

 public:
  explicit SpanwiseAirloadsPlot(QWidget* parent = nullptr);

  void setAirloads(const DesignAirloads& airloads);
  // The azimuth shown: the nearest of the airloads' azimuths to psi_deg.
  void setAzimuth(double psi_deg);
  double azimuthDeg() const;
  const QwtPlotCurve* liftCurve() const { return lift_; }
  const QwtPlotCurve* inflowCurve() const { return inflow_; }

  QString csv() const override;

 private:
  void refresh();

  DesignAirloads data_;
  std::size_t k_ = 0;
  QwtPlotCurve* lift_ = nullptr;
  QwtPlotCurve* inflow_ = nullptr;
};

class InflowDiskMap : public LivePlot {
  Q_OBJECT

 public:
  explicit InflowDiskMap(QWidget* parent = nullptr);

  void setAirloads(const DesignAirloads& airloads);
  // The inflow the map shows at disk point (y/R, -x/R) of the plot: the bilinear interpolation
  // in r and psi (periodic), NaN off the stations' annulus (drawn transparent).
  double valueAt(double plot_x, double plot_y) const;
  bool hasData() const { return !data_.empty(); }

  QString csv() const override;

 private:
  DesignAirloads data_;
  QwtPlotSpectrogram* map_ = nullptr;
};

}  // namespace rotorstudio::ui
