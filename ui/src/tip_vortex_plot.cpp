#include "rotorstudio/ui/tip_vortex_plot.hpp"

#include <qwt_interval.h>
#include <qwt_legend.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_rescaler.h>

#include <QVector>

#include <array>

#include <algorithm>
#include <cmath>
#include <exception>
#include <numbers>

#include "rotorstudio/inflow/blade_tip_vortices.hpp"
#include "rotorstudio/ui/azimuth_degrees.hpp"

namespace rotorstudio::ui {

namespace {

const std::array<QColor, 6> kBladeColours = {QColor(31, 119, 180),  QColor(214, 39, 40),
                                             QColor(44, 160, 44),   QColor(255, 127, 14),
                                             QColor(148, 103, 189), QColor(140, 86, 75)};

// The plot's vertical coordinate of a hub-frame point: y seen from above, z from the side.
double vertical(TipVortexPlot::View view, const Eigen::Vector3d& p) {
  return view == TipVortexPlot::View::Top ? p.y() : p.z();
}

}  // namespace

TipVortexPlot::TipVortexPlot(View view, QWidget* parent)
    : LivePlot(view == View::Top ? tr("Tip vortices from above (x aft, y starboard, z up)")
                                 : tr("Tip vortices from the side (x aft, y starboard, z up)"),
               parent),
      view_(view) {
  setObjectName(view == View::Top ? QStringLiteral("tipVortexTopView")
                                  : QStringLiteral("tipVortexSideView"));
  setAxisTitle(QwtAxis::XBottom, tr("x/R (aft \u2192)"));
  setAxisTitle(QwtAxis::YLeft,
               view == View::Top ? tr("y/R (starboard \u2192)") : tr("z/R (up \u2191)"));
  disk_ = new QwtPlotCurve(tr("rotor disk"));
  disk_->setPen(QColor(90, 90, 90), 1.2, Qt::DashLine);
  disk_->setItemAttribute(QwtPlotItem::AutoScale, true);
  QVector<QPointF> outline;
  if (view == View::Top) {
    for (int k = 0; k <= 120; ++k) {
      const double a = 2.0 * std::numbers::pi * k / 120.0;
      outline.push_back({std::cos(a), std::sin(a)});
    }
  } else {
    outline = {{-1.0, 0.0}, {1.0, 0.0}};  // the disk edge-on, the shaft plane
  }
  disk_->setSamples(outline);
  disk_->setRenderHint(QwtPlotItem::RenderAntialiased, true);
  disk_->setLegendAttribute(QwtPlotCurve::LegendShowLine, true);
  disk_->attach(this);
  rescaler_ = new QwtPlotRescaler(canvas(), QwtAxis::XBottom, QwtPlotRescaler::Fitting);
  rescaler_->setAspectRatio(QwtAxis::YLeft, 1.0);
  rescaler_->setAspectRatio(QwtAxis::YRight, 0.0);
  rescaler_->setAspectRatio(QwtAxis::XTop, 0.0);
  insertLegend(new QwtLegend, QwtPlot::BottomLegend);
  setWake({});
}

void TipVortexPlot::setWake(const DesignWake& wake) {
  wake_ = wake;
  for (QwtPlotCurve* c : blades_) {
    c->detach();
    delete c;
  }
  blades_.clear();
  std::vector<inflow::BladeTipVortex> vortices;
  QString problem;
  try {
    vortices = inflow::bladeTipVortices(wake_.geometry, wake_.blades);
  } catch (const std::exception& e) {
    problem = QString::fromStdString(e.what());
  }
  for (std::size_t k = 0; k < vortices.size(); ++k) {
    auto* curve = new QwtPlotCurve(
        tr("blade %1 (\u03c8 = %2 deg)")
            .arg(k + 1)
            .arg(360.0 * static_cast<double>(k) / static_cast<double>(vortices.size())));
    QVector<QPointF> points;
    for (const Eigen::Vector3d& p : vortices[k].markers)
      points.push_back({p.x(), vertical(view_, p)});
    curve->setSamples(points);
    curve->setPen(kBladeColours[k % kBladeColours.size()], 1.4);
    curve->setRenderHint(QwtPlotItem::RenderAntialiased, true);
    curve->setLegendAttribute(QwtPlotCurve::LegendShowLine, true);
    curve->attach(this);
    blades_.push_back(curve);
  }
  disk_->setVisible(!vortices.empty());
  rescaler_->setEnabled(!vortices.empty());
  if (vortices.empty()) {  // the empty state hides the data axes: scaled to the data again
    setAxisAutoScale(QwtAxis::XBottom, true);
    setAxisAutoScale(QwtAxis::YLeft, true);
  } else {  // the wake and the disk in view, 5 % beyond
    QRectF box = disk_->boundingRect();
    for (const QwtPlotCurve* c : blades_)
      box = box.united(c->boundingRect());
    const double pad = 0.05 * std::max(box.width(), box.height());
    rescaler_->setIntervalHint(QwtAxis::XBottom, QwtInterval(box.left() - pad, box.right() + pad));
    rescaler_->setIntervalHint(QwtAxis::YLeft, QwtInterval(box.top() - pad, box.bottom() + pad));
    rescaler_->rescale();
  }
  if (!vortices.empty()) {
    setTitle(tr("Tip vortices of the %1 from %2 (x aft, y starboard, z up)")
                 .arg(wake_.label, view_ == View::Top ? tr("above") : tr("the side")));
  } else if (!problem.isEmpty()) {
    setEmptyText(tr("The tip vortices cannot be drawn: %1").arg(problem));
  } else if (wake_.inflow.isEmpty()) {
    setEmptyText(tr("Evaluate a design with the Free vortex wake inflow to see its tip vortices"));
  } else {
    setEmptyText(tr("The last evaluation used %1 inflow, which has no wake geometry: choose Free "
                    "vortex wake as Inflow and evaluate again to see the tip vortices")
                     .arg(wake_.inflow));
  }
  setHasData(!vortices.empty());
  markDirty();
}

QString TipVortexPlot::csv() const {
  QString out = QStringLiteral("blade,age_deg,x_over_R,y_over_R,z_over_R,far\n");
  std::vector<inflow::BladeTipVortex> vortices;
  try {
    vortices = inflow::bladeTipVortices(wake_.geometry, wake_.blades);
  } catch (const std::exception&) {
    return out;  // the plot says why
  }
  for (std::size_t k = 0; k < vortices.size(); ++k) {
    for (std::size_t j = 0; j < vortices[k].markers.size(); ++j) {
      const Eigen::Vector3d& p = vortices[k].markers[j];
      out += QString::number(k + 1) + QLatin1Char(',') +
             csvNumber(azimuthDegrees(static_cast<double>(j) * wake_.geometry.dpsi)) +
             QLatin1Char(',') + csvNumber(p.x()) + QLatin1Char(',') + csvNumber(p.y()) +
             QLatin1Char(',') + csvNumber(p.z()) + QLatin1Char(',') +
             (vortices[k].far[j] ? QStringLiteral("1") : QStringLiteral("0")) + QLatin1Char('\n');
    }
  }
  return out;
}

}  // namespace rotorstudio::ui
