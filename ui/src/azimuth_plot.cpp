#include "rotorstudio/ui/azimuth_plot.hpp"

#include <qwt_legend.h>
#include <qwt_plot_curve.h>

#include <QVector>

#include <array>
#include <cmath>
#include <utility>

namespace rotorstudio::ui {

namespace {

void setSeries(QwtPlotCurve* curve, const AzimuthResponse& r,
               const std::vector<double> AzimuthResponse::*series) {
  const std::vector<double>& y = r.*series;
  QVector<QPointF> points;
  for (std::size_t i = 0; i < y.size() && i < r.psi_deg.size(); ++i) {
    if (std::isfinite(y[i]))  // a diverged response is left out, never drawn
      points.push_back(QPointF(r.psi_deg[i], y[i]));
  }
  curve->setSamples(points);
}

}  // namespace

AzimuthPlot::AzimuthPlot(const QString& title, std::vector<AzimuthChannel> channels,
                         QWidget* parent)
    : LivePlot(title, parent), channels_(std::move(channels)) {
  setAxisTitle(QwtAxis::XBottom, tr("azimuth psi (deg)"));
  setAxisScale(QwtAxis::XBottom, 0.0, 360.0, 90.0);
  for (const AzimuthChannel& c : channels_) {
    auto* baseline = new QwtPlotCurve(c.name + tr(" baseline"));
    baseline->setPen(c.colour, 1.5, Qt::DashLine);
    auto* best = new QwtPlotCurve(c.name + tr(" best"));
    best->setPen(c.colour, 2.0, Qt::SolidLine);
    for (QwtPlotCurve* curve : {baseline, best}) {
      curve->setRenderHint(QwtPlotItem::RenderAntialiased, true);
      curve->setLegendAttribute(QwtPlotCurve::LegendShowLine, true);
      curve->setYAxis(c.axis);
      curve->attach(this);
    }
    baseline_curves_.push_back(baseline);
    best_curves_.push_back(best);
    if (c.axis == QwtAxis::YRight)
      setAxisVisible(QwtAxis::YRight, true);
  }
  insertLegend(new QwtLegend, QwtPlot::BottomLegend);
  clear();
}

void AzimuthPlot::setResponses(const AzimuthResponse& baseline, const AzimuthResponse& best) {
  baseline_ = baseline;
  best_ = best;
  for (std::size_t k = 0; k < channels_.size(); ++k) {
    setSeries(baseline_curves_[k], baseline_, channels_[k].series);
    setSeries(best_curves_[k], best_, channels_[k].series);
  }
  setHasData(!baseline_.empty() || !best_.empty());
  markDirty();
}

void AzimuthPlot::clear() {
  setResponses({}, {});
}

QString AzimuthPlot::csv() const {
  QString out = QStringLiteral("psi_deg");
  for (const AzimuthChannel& c : channels_)
    out += QStringLiteral(",%1 baseline (%2),%1 best (%2)").arg(c.key, c.unit);
  out += QLatin1Char('\n');
  const AzimuthResponse& grid = baseline_.empty() ? best_ : baseline_;
  for (std::size_t i = 0; i < grid.psi_deg.size(); ++i) {
    out += csvNumber(grid.psi_deg[i]);
    for (const AzimuthChannel& c : channels_) {
      for (const AzimuthResponse* r : {&baseline_, &best_}) {
        const std::vector<double>& y = r->*c.series;
        out += QLatin1Char(',') + (i < y.size() ? csvNumber(y[i]) : QString());
      }
    }
    out += QLatin1Char('\n');
  }
  return out;
}

namespace {

// The three channels of each azimuth plot, in this order of colours.
const std::array<QColor, 3> kChannelColours = {QColor(31, 119, 180), QColor(44, 160, 44),
                                               QColor(214, 39, 40)};

struct ChannelSpec {
  QString name, key, unit;
  std::vector<double> AzimuthResponse::*series;
  QwtAxisId axis;
};

AzimuthPlot* makePlot(const QString& object_name, const QString& title, const QString& left,
                      const QString& right, const std::array<ChannelSpec, 3>& specs,
                      QWidget* parent) {
  std::vector<AzimuthChannel> channels;
  for (std::size_t k = 0; k < specs.size(); ++k)
    channels.push_back({specs[k].name, specs[k].key, specs[k].unit, specs[k].series, specs[k].axis,
                        kChannelColours[k]});
  auto* plot = new AzimuthPlot(title, std::move(channels), parent);
  plot->setObjectName(object_name);
  plot->setAxisTitle(QwtAxis::YLeft, left);
  plot->setAxisTitle(QwtAxis::YRight, right);
  return plot;
}

}  // namespace

AzimuthPlot* makeTipResponsePlot(QWidget* parent) {
  return makePlot(QStringLiteral("tipResponsePlot"), QObject::tr("Blade tip response"),
                  QObject::tr("deflection / R"), QObject::tr("torsion (deg)"),
                  {{{QObject::tr("flap w/R"), QStringLiteral("flap"), QStringLiteral("w/R"),
                     &AzimuthResponse::flap, QwtAxis::YLeft},
                    {QObject::tr("lag v/R"), QStringLiteral("lag"), QStringLiteral("v/R"),
                     &AzimuthResponse::lag, QwtAxis::YLeft},
                    {QObject::tr("torsion (deg)"), QStringLiteral("torsion"), QStringLiteral("deg"),
                     &AzimuthResponse::torsion_deg, QwtAxis::YRight}}},
                  parent);
}

AzimuthPlot* makeHubLoadPlot(QWidget* parent) {
  // The model units of the axes (m0 the reference mass per length, Omega the rotor speed, R the
  // radius), in ASCII for CSV headers.
  const QString kForceUnit = QStringLiteral("m0 Omega^2 R^2");
  const QString kMomentUnit = QStringLiteral("m0 Omega^2 R^3");
  return makePlot(
      QStringLiteral("hubLoadPlot"), QObject::tr("Fixed-frame hub loads"),
      QObject::tr("force Fz (m\u2080\u03a9\u00b2R\u00b2)"),
      QObject::tr("moments Mx, My (m\u2080\u03a9\u00b2R\u00b3)"),
      {{{QObject::tr("Fz"), QStringLiteral("Fz"), kForceUnit, &AzimuthResponse::Fz, QwtAxis::YLeft},
        {QObject::tr("Mx"), QStringLiteral("Mx"), kMomentUnit, &AzimuthResponse::Mx,
         QwtAxis::YRight},
        {QObject::tr("My"), QStringLiteral("My"), kMomentUnit, &AzimuthResponse::My,
         QwtAxis::YRight}}},
      parent);
}

}  // namespace rotorstudio::ui
