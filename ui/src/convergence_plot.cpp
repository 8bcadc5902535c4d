#include "rotorstudio/ui/convergence_plot.hpp"

#include <qwt_legend.h>
#include <qwt_plot_curve.h>
#include <qwt_symbol.h>

#include <QPen>
#include <QVector>

#include <algorithm>
#include <cmath>

namespace rotorstudio::ui {

namespace {

QwtPlotCurve* makeCurve(const QString& title, const QColor& colour, Qt::PenStyle style) {
  auto* curve = new QwtPlotCurve(title);
  curve->setPen(colour, 2.0, style);
  curve->setRenderHint(QwtPlotItem::RenderAntialiased, true);
  curve->setLegendAttribute(QwtPlotCurve::LegendShowLine, true);
  curve->setLegendAttribute(QwtPlotCurve::LegendShowSymbol, true);
  curve->setSymbol(new QwtSymbol(QwtSymbol::Ellipse, QBrush(colour), QPen(colour), QSize(6, 6)));
  return curve;
}

}  // namespace

ConvergencePlot::ConvergencePlot(QWidget* parent) : GenerationPlot(tr("GA convergence"), parent) {
  setObjectName(QStringLiteral("convergencePlot"));
  setAxisTitle(QwtAxis::XBottom, tr("generation"));
  setAxisTitle(QwtAxis::YLeft, tr("objective J"));
  best_ = makeCurve(tr("best"), QColor(31, 119, 180), Qt::SolidLine);
  mean_ = makeCurve(tr("mean"), QColor(255, 127, 14), Qt::DashLine);
  best_->attach(this);
  mean_->attach(this);
  insertLegend(new QwtLegend, QwtPlot::BottomLegend);
  clear();
}

void ConvergencePlot::updateCurves() {
  QVector<QPointF> best, mean;
  for (const ConvergencePoint& p : points()) {
    if (std::isfinite(p.best))
      best.push_back(QPointF(p.generation, p.best));
    if (std::isfinite(p.mean))
      mean.push_back(QPointF(p.generation, p.mean));
  }
  best_->setSamples(best);
  mean_->setSamples(mean);
  scaleGenerationAxis();
  setAxisAutoScale(QwtAxis::YLeft, true);
  markDirty();
}

QString ConvergencePlot::csv() const {
  QString out = QStringLiteral("generation,best,mean\n");
  for (const ConvergencePoint& p : points()) {
    out += QString::number(p.generation) + QLatin1Char(',') + csvNumber(p.best) + QLatin1Char(',') +
           csvNumber(p.mean) + QLatin1Char('\n');
  }
  return out;
}

}  // namespace rotorstudio::ui
