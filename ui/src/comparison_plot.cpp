#include "rotorstudio/ui/comparison_plot.hpp"

#include <qwt_column_symbol.h>
#include <qwt_legend.h>
#include <qwt_plot_multi_barchart.h>
#include <qwt_text.h>

#include <QVector>

#include "rotorstudio/loads/load_vector.hpp"
#include "rotorstudio/ui/load_name_scale_draw.hpp"

namespace rotorstudio::ui {

namespace {

QColor colourOf(std::size_t design) {
  static const std::array<QColor, 5> colours = {QColor(150, 150, 150), QColor(31, 119, 180),
                                                QColor(255, 127, 14), QColor(44, 160, 44),
                                                QColor(148, 103, 189)};
  return colours[design % colours.size()];
}

}  // namespace

ComparisonPlot::ComparisonPlot(QWidget* parent)
    : LivePlot(tr("4/rev hub loads of the compared designs"), parent) {
  setObjectName(QStringLiteral("comparisonPlot"));
  setLoadNameAxis(*this);
  setAxisTitle(QwtAxis::YLeft, tr("normalised amplitude"));
  chart_ = new QwtPlotMultiBarChart;
  chart_->setStyle(QwtPlotMultiBarChart::Grouped);
  chart_->setLayoutPolicy(QwtPlotAbstractBarChart::ScaleSamplesToAxes);
  chart_->setLayoutHint(0.8);
  chart_->setItemAttribute(QwtPlotItem::Legend, true);
  chart_->attach(this);
  insertLegend(new QwtLegend, QwtPlot::BottomLegend);
  // Before the first comparison: a neutral scale (Qwt's empty default is 0-1000) and a hint.
  setAxisScale(QwtAxis::YLeft, 0.0, 1.0);
  setFooter(tr("Evaluate a design to compare it with the baseline and the run's best"));
}

void ComparisonPlot::setComparison(const Comparison& comparison) {
  comparison_ = comparison;
  QList<QwtText> titles;
  for (std::size_t d = 0; d < comparison.columns.size(); ++d) {
    titles.push_back(QwtText(comparison.columns[d].label));
    auto* symbol = new QwtColumnSymbol(QwtColumnSymbol::Box);
    symbol->setFrameStyle(QwtColumnSymbol::Plain);
    symbol->setLineWidth(1);
    symbol->setPalette(QPalette(colourOf(d)));
    chart_->setSymbol(static_cast<int>(d), symbol);
  }
  chart_->setBarTitles(titles);
  chart_->legendChanged();  // one legend entry per design
  QVector<QwtSetSample> samples;
  for (std::size_t load = 0; load < 6; ++load) {
    QVector<double> bars;
    for (const ComparisonColumn& c : comparison.columns)
      bars.push_back(c.result.converged ? c.result.normalized[load] : 0.0);
    samples.push_back(QwtSetSample(static_cast<double>(load), bars));
  }
  chart_->setSamples(samples);
  setAxisAutoScale(QwtAxis::YLeft, true);
  setFooter(QwtText());
  markDirty();
}

QString ComparisonPlot::csv() const {
  QString out = QStringLiteral("design,converged");
  for (const char* name : loads::kLoadNames)
    out += QLatin1Char(',') + QString::fromLatin1(name);
  out += QLatin1Char('\n');
  for (const ComparisonColumn& c : comparison_.columns) {
    out += QLatin1Char('"') + c.label + QStringLiteral("\",") +
           (c.result.converged ? QStringLiteral("true") : QStringLiteral("false"));
    for (double v : c.result.normalized)
      out += QLatin1Char(',') + csvNumber(v);
    out += QLatin1Char('\n');
  }
  return out;
}

}  // namespace rotorstudio::ui
