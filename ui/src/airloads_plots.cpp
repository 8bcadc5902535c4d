#include "rotorstudio/ui/airloads_plots.hpp"

#include <qwt_color_map.h>
#include <qwt_interval.h>
#include <qwt_legend.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_spectrogram.h>
#include <qwt_raster_data.h>
#include <qwt_scale_widget.h>
#include <qwt_text.h>

#include <QPen>
#include <QVector>

#include <algorithm>
#include <cmath>
#include <limits>

#include "rotorstudio/inflow/free_wake.hpp"
#include "rotorstudio/ui/azimuth_degrees.hpp"

namespace rotorstudio::ui {

namespace {

// The total inflow of `data` at radius r and azimuth psi (rad): bilinear, periodic in psi (the
// free wake's azimuthWeights), held
// beyond the last station up to the tip; NaN inboard of the first station or beyond the tip.
double inflowAt(const DesignAirloads& data, double r, double psi) {
  const std::vector<double>& x = data.airloads.r;
  if (data.empty() || r < x.front() || r > 1.0)
    return std::numeric_limits<double>::quiet_NaN();
  const Eigen::MatrixXd& lambda = data.airloads.lambda;
  const auto n = static_cast<Eigen::Index>(x.size());
  Eigen::Index j1 = std::upper_bound(x.begin(), x.end(), r) - x.begin();
  Eigen::Index j0 = std::max<Eigen::Index>(j1 - 1, 0);
  j1 = std::min(j1, n - 1);
  const double t = j1 == j0
                       ? 0.0
                       : (r - x[static_cast<std::size_t>(j0)]) /
                             (x[static_cast<std::size_t>(j1)] - x[static_cast<std::size_t>(j0)]);
  const inflow::AzimuthWeights w = inflow::azimuthWeights(data.psi, psi);
  const auto at = [&](std::size_t k) {
    const auto column = static_cast<Eigen::Index>(k);
    return (1.0 - t) * lambda(j0, column) + t * lambda(j1, column);
  };
  return w.w0 * at(w.k0) + w.w1 * at(w.k1);
}

// The map's data: plot x = y/R (advancing side right), plot y = -x/R (nose up), so the blade
// at azimuth psi lies along (sin psi, -cos psi).
class DiskRaster : public QwtRasterData {
 public:
  DiskRaster(const DesignAirloads& data, QwtInterval range) : data_(data), range_(range) {}
  QwtInterval interval(Qt::Axis axis) const override {
    return axis == Qt::ZAxis ? range_ : QwtInterval(-1.0, 1.0);
  }
  double value(double x, double y) const override {
    return inflowAt(data_, std::hypot(x, y), std::atan2(x, -y));
  }

 private:
  const DesignAirloads& data_;
  QwtInterval range_;
};

QwtLinearColorMap* inflowColours() {
  auto* map = new QwtLinearColorMap(QColor(49, 54, 149), QColor(165, 0, 38));
  map->addColorStop(0.25, QColor(116, 173, 209));
  map->addColorStop(0.5, QColor(255, 255, 191));
  map->addColorStop(0.75, QColor(244, 109, 67));
  return map;
}

}  // namespace

SpanwiseAirloadsPlot::SpanwiseAirloadsPlot(QWidget* parent)
    : LivePlot(tr("Spanwise airloads (evaluate a design to see them)"), parent) {
  setObjectName(QStringLiteral("spanwiseAirloadsPlot"));
  setAxisTitle(QwtAxis::XBottom, tr("radius r/R"));
  setAxisTitle(QwtAxis::YLeft, tr("section lift M\u00b2 c_l"));
  setAxisVisible(QwtAxis::YRight, true);
  setAxisTitle(QwtAxis::YRight, tr("inflow \u03bb (v / \u03a9R)"));
  setAxisScale(QwtAxis::XBottom, 0.0, 1.0);
  lift_ = new QwtPlotCurve(tr("M\u00b2 c_l"));
  lift_->setPen(QColor(31, 119, 180), 2.0);
  lift_->attach(this);
  inflow_ = new QwtPlotCurve(tr("\u03bb"));
  inflow_->setPen(QColor(214, 39, 40), 2.0);
  inflow_->setYAxis(QwtAxis::YRight);
  inflow_->attach(this);
  insertLegend(new QwtLegend, QwtPlot::BottomLegend);
  setEmptyText(tr("Evaluate a design to see its airloads"));
  setHasData(false);
}

void SpanwiseAirloadsPlot::setAirloads(const DesignAirloads& airloads) {
  const double psi = azimuthDeg();
  data_ = airloads;
  setAzimuth(psi);
}

void SpanwiseAirloadsPlot::setAzimuth(double psi_deg) {
  k_ = 0;
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < data_.psi.size(); ++k) {
    const double d = std::abs(std::remainder(azimuthDegrees(data_.psi[k]) - psi_deg, 360.0));
    if (d < nearest) {
      nearest = d;
      k_ = k;
    }
  }
  refresh();
}

double SpanwiseAirloadsPlot::azimuthDeg() const {
  return data_.psi.empty() ? 0.0 : azimuthDegrees(data_.psi[k_]);
}

void SpanwiseAirloadsPlot::refresh() {
  QVector<QPointF> lift, inflow;
  if (!data_.empty()) {
    const auto k = static_cast<Eigen::Index>(k_);
    for (std::size_t j = 0; j < data_.airloads.r.size(); ++j) {
      const auto row = static_cast<Eigen::Index>(j);
      const double m = data_.airloads.mach(row, k);
      lift.append({data_.airloads.r[j], m * m * data_.airloads.cl(row, k)});
      inflow.append({data_.airloads.r[j], data_.airloads.lambda(row, k)});
    }
    setTitle(tr("Spanwise airloads of the %1 at \u03c8 = %2 deg")
                 .arg(data_.label)
                 .arg(azimuthDeg(), 0, 'f', 1));
  } else {
    setTitle(tr("Spanwise airloads (evaluate a design to see them)"));
  }
  lift_->setSamples(lift);
  inflow_->setSamples(inflow);
  setHasData(!data_.empty());
  markDirty();
}

QString SpanwiseAirloadsPlot::csv() const {
  QString out = QStringLiteral("psi_deg,r_over_R,M2_cl,lambda\n");
  if (data_.empty())
    return out;
  const auto k = static_cast<Eigen::Index>(k_);
  for (std::size_t j = 0; j < data_.airloads.r.size(); ++j) {
    const auto row = static_cast<Eigen::Index>(j);
    const double m = data_.airloads.mach(row, k);
    out += csvNumber(azimuthDeg()) + QLatin1Char(',') + csvNumber(data_.airloads.r[j]) +
           QLatin1Char(',') + csvNumber(m * m * data_.airloads.cl(row, k)) + QLatin1Char(',') +
           csvNumber(data_.airloads.lambda(row, k)) + QLatin1Char('\n');
  }
  return out;
}

InflowDiskMap::InflowDiskMap(QWidget* parent)
    : LivePlot(tr("Inflow over the disk (evaluate a design to see it)"), parent) {
  setObjectName(QStringLiteral("inflowDiskMap"));
  setAxisTitle(QwtAxis::XBottom, tr("y/R (advancing side \u2192)"));
  setAxisTitle(QwtAxis::YLeft, tr("\u2212x/R (nose \u2191)"));
  setAxisScale(QwtAxis::XBottom, -1.05, 1.05);
  setAxisScale(QwtAxis::YLeft, -1.05, 1.05);
  setAxisVisible(QwtAxis::YRight, true);
  setAxisTitle(QwtAxis::YRight, tr("inflow \u03bb (v / \u03a9R)"));
  axisWidget(QwtAxis::YRight)->setColorBarEnabled(true);
  map_ = new QwtPlotSpectrogram(tr("\u03bb"));
  map_->setRenderThreadCount(1);
  map_->attach(this);
}

void InflowDiskMap::setAirloads(const DesignAirloads& airloads) {
  data_ = airloads;
  if (data_.empty()) {
    map_->setData(nullptr);
    setTitle(tr("Inflow over the disk (evaluate a design to see it)"));
    markDirty();
    return;
  }
  const double low = data_.airloads.lambda.minCoeff(), high = data_.airloads.lambda.maxCoeff();
  const QwtInterval range(low, high > low ? high : low + 1e-6);
  map_->setColorMap(inflowColours());
  map_->setData(new DiskRaster(data_, range));
  axisWidget(QwtAxis::YRight)->setColorMap(range, inflowColours());
  setAxisScale(QwtAxis::YRight, range.minValue(), range.maxValue());
  setTitle(tr("Inflow \u03bb over the disk, %1").arg(data_.label));
  markDirty();
}

double InflowDiskMap::valueAt(double plot_x, double plot_y) const {
  return inflowAt(data_, std::hypot(plot_x, plot_y), std::atan2(plot_x, -plot_y));
}

QString InflowDiskMap::csv() const {
  QString out = QStringLiteral("psi_deg,r_over_R,lambda\n");
  if (data_.empty())
    return out;
  for (std::size_t k = 0; k < data_.psi.size(); ++k) {
    for (std::size_t j = 0; j < data_.airloads.r.size(); ++j) {
      out += csvNumber(azimuthDegrees(data_.psi[k])) + QLatin1Char(',') +
             csvNumber(data_.airloads.r[j]) + QLatin1Char(',') +
             csvNumber(data_.airloads.lambda(static_cast<Eigen::Index>(j),
                                             static_cast<Eigen::Index>(k))) +
             QLatin1Char('\n');
    }
  }
  return out;
}

}  // namespace rotorstudio::ui
