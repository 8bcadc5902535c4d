#include "rotorstudio/ui/reduction_plot.hpp"

#include <qwt_column_symbol.h>
#include <qwt_plot_barchart.h>
#include <qwt_plot_marker.h>
#include <qwt_text.h>

#include <QVector>

#include <algorithm>
#include <cmath>

#include "rotorstudio/loads/load_vector.hpp"
#include "rotorstudio/ui/load_name_scale_draw.hpp"

namespace rotorstudio::ui {

namespace {

// Green bars for reductions, red ones for increases.
class SignedBarChart : public QwtPlotBarChart {
 public:
  SignedBarChart() {
    setLayoutPolicy(QwtPlotAbstractBarChart::ScaleSamplesToAxes);
    setLayoutHint(0.6);  // of the distance between two loads
  }
  QwtColumnSymbol* specialSymbol(int /*index*/, const QPointF& sample) const override {
    auto* symbol = new QwtColumnSymbol(QwtColumnSymbol::Box);
    symbol->setFrameStyle(QwtColumnSymbol::Plain);
    symbol->setLineWidth(1);
    const QColor colour = sample.y() >= 0.0 ? QColor(44, 160, 44) : QColor(214, 39, 40);
    symbol->setPalette(QPalette(colour));
    return symbol;
  }
};

}  // namespace

ReductionPlot::ReductionPlot(QWidget* parent)
    : LivePlot(tr("4/rev hub-load reduction vs baseline"), parent) {
  setObjectName(QStringLiteral("reductionPlot"));
  setLoadNameAxis(*this);
  setAxisTitle(QwtAxis::XBottom, tr("4/rev hub load (fixed frame)"));
  setAxisTitle(QwtAxis::YLeft, tr("reduction (%)"));
  zero_ = new QwtPlotMarker;
  zero_->setLineStyle(QwtPlotMarker::HLine);
  zero_->setLinePen(Qt::black, 1.0);
  zero_->setYValue(0.0);
  zero_->attach(this);
  chart_ = new SignedBarChart;
  chart_->attach(this);
  clear();
}

void ReductionPlot::setReductions(const std::array<double, 6>& percent) {
  reductions_ = percent;
  QVector<QPointF> samples;
  double low = 0.0, high = 0.0;
  for (std::size_t i = 0; i < percent.size(); ++i) {
    const double v = std::isfinite(percent[i]) ? percent[i] : 0.0;
    samples.push_back(QPointF(static_cast<double>(i), v));
    low = std::min(low, v);
    high = std::max(high, v);
  }
  chart_->setSamples(samples);
  zero_->setVisible(true);
  setHasData(true);
  // Zero always in view, 10 % room beyond the longest bar, at least 10 points of range.
  const double span = std::max(high - low, 10.0);
  const double pad = 0.1 * span;
  const double bottom = low < 0.0 ? low - pad : (high > 0.0 ? 0.0 : -0.5 * span);
  const double top = high > 0.0 ? high + pad : (low < 0.0 ? 0.0 : 0.5 * span);
  setAxisScale(QwtAxis::YLeft, bottom, top);
  markDirty();
}

void ReductionPlot::clear() {
  reductions_.reset();
  chart_->setSamples(QVector<QPointF>());
  setAxisScale(QwtAxis::YLeft, -10.0, 10.0);
  zero_->setVisible(false);  // not through the empty plot's text
  setHasData(false);
  markDirty();
}

QString ReductionPlot::csv() const {
  QString out = QStringLiteral("load,reduction_percent\n");
  if (!reductions_)
    return out;
  for (std::size_t i = 0; i < 6; ++i) {
    out += QString::fromLatin1(loads::kLoadNames[i]) + QLatin1Char(',') +
           csvNumber((*reductions_)[i]) + QLatin1Char('\n');
  }
  return out;
}

}  // namespace rotorstudio::ui
