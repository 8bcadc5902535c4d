#include "rotorstudio/ui/design_plot.hpp"

#include <qwt_legend.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_marker.h>
#include <qwt_symbol.h>

#include <QPen>
#include <QVector>

#include <algorithm>
#include <cmath>

#include "rotorstudio/model/design_vector.hpp"
#include "rotorstudio/ui/design_colours.hpp"

namespace rotorstudio::ui {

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
  one_ = new QwtPlotMarker;
  one_->setLineStyle(QwtPlotMarker::HLine);
  one_->setYValue(1.0);
  one_->setLinePen(QColor(120, 120, 120), 1.0, Qt::DotLine);
  one_->attach(this);
  for (std::size_t k = 0; k < 4; ++k) {
    auto* curve = new QwtPlotCurve(QString::fromLatin1(model::kDesignVariableNames[k]));
    curve->setPen(designColours()[k], 2.0);
    curve->setRenderHint(QwtPlotItem::RenderAntialiased, true);
    curve->setLegendAttribute(QwtPlotCurve::LegendShowLine, true);
    curve->setSymbol(new QwtSymbol(QwtSymbol::Ellipse, QBrush(designColours()[k]),
                                   QPen(designColours()[k]), QSize(5, 5)));
    curve->attach(this);
    curves_[k] = curve;
  }
  insertLegend(new QwtLegend, QwtPlot::BottomLegend);
  clear();
}

void DesignPlot::updateCurves() {
  for (std::size_t k = 0; k < 4; ++k) {
    QVector<QPointF> samples;
    for (const DesignPoint& p : points()) {
      if (std::isfinite(p.ratio[k]))
        samples.push_back(QPointF(p.generation, p.ratio[k]));
    }
    curves_[k]->setSamples(samples);
  }
  one_->setVisible(!points().empty());  // no line at 1 on an empty plot's scale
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
