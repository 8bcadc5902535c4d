#include "rotorstudio/ui/design_plot.hpp"

#include <qwt_legend.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_marker.h>
#include <qwt_symbol.h>

#include <QPen>
#include <QVector>

#include <algorithm>

#include "rotorstudio/model/design_vector.hpp"

namespace rotorstudio::ui {

namespace {

const std::array<QColor, 4> kColours = {QColor(31, 119, 180), QColor(44, 160, 44),
                                        QColor(214, 39, 40), QColor(148, 103, 189)};

}  // namespace

DesignPoint designPoint(int generation, const std::array<double, 4>& design,
                        const std::array<double, 4>& baseline) {
  DesignPoint p;
  p.generation = generation;
  for (std::size_t k = 0; k < 4; ++k)
    p.ratio[k] = design[k] / baseline[k];
  return p;
}

DesignPlot::DesignPlot(QWidget* parent)
    : GenerationPlot(tr("Best design per generation (over the baseline)"), parent) {
  setObjectName(QStringLiteral("designPlot"));
  setAxisTitle(QwtAxis::XBottom, tr("generation"));
  setAxisTitle(QwtAxis::YLeft, tr("X / X baseline"));
  auto* one = new QwtPlotMarker;
  one->setLineStyle(QwtPlotMarker::HLine);
  one->setYValue(1.0);
  one->setLinePen(QColor(120, 120, 120), 1.0, Qt::DotLine);
  one->attach(this);
  for (std::size_t k = 0; k < 4; ++k) {
    auto* curve = new QwtPlotCurve(QString::fromLatin1(model::kDesignVariableNames[k]));
    curve->setPen(kColours[k], 2.0);
    curve->setRenderHint(QwtPlotItem::RenderAntialiased, true);
    curve->setLegendAttribute(QwtPlotCurve::LegendShowLine, true);
    curve->setSymbol(
        new QwtSymbol(QwtSymbol::Ellipse, QBrush(kColours[k]), QPen(kColours[k]), QSize(5, 5)));
    curve->attach(this);
    curves_[k] = curve;
  }
  insertLegend(new QwtLegend, QwtPlot::BottomLegend);
  updateCurves();
}

void DesignPlot::updateCurves() {
  for (std::size_t k = 0; k < 4; ++k) {
    QVector<QPointF> samples;
    for (const DesignPoint& p : points())
      samples.push_back(QPointF(p.generation, p.ratio[k]));
    curves_[k]->setSamples(samples);
  }
  scaleGenerationAxis();
  setAxisAutoScale(QwtAxis::YLeft, true);
  markDirty();
}

QString DesignPlot::csv() const {
  QString out = QStringLiteral("generation,EIy_ratio,EIz_ratio,GJ_ratio,mass_ratio\n");
  for (const DesignPoint& p : points()) {
    out += QString::number(p.generation);
    for (double r : p.ratio)
      out += QLatin1Char(',') + csvNumber(r);
    out += QLatin1Char('\n');
  }
  return out;
}

}  // namespace rotorstudio::ui
