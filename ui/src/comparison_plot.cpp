#include "rotorstudio/ui/comparison_plot.hpp"

#include <qwt_column_symbol.h>
#include <qwt_legend.h>
#include <qwt_plot_multi_barchart.h>
#include <qwt_text.h>

#include <QStringList>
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

const QColor kWarningColour(176, 0, 32);

}  // namespace

ComparisonPlot::ComparisonPlot(QWidget* parent)
    : LivePlot(tr("4/rev hub loads of the compared designs"), parent) {
  setObjectName(QStringLiteral("comparisonPlot"));
  setLoadNameAxis(*this);
  setAxisTitle(QwtAxis::XBottom, tr("4/rev hub load (fixed frame)"));
  setAxisTitle(QwtAxis::YLeft, tr("4/rev amplitude (F / T, M / Q)"));
  chart_ = new QwtPlotMultiBarChart;
  chart_->setStyle(QwtPlotMultiBarChart::Grouped);
  chart_->setLayoutPolicy(QwtPlotAbstractBarChart::ScaleSamplesToAxes);
  chart_->setLayoutHint(0.8);
  chart_->setItemAttribute(QwtPlotItem::Legend, true);
  chart_->attach(this);
  insertLegend(new QwtLegend, QwtPlot::BottomLegend);
  setEmptyText(tr("Evaluate a design to compare it with the baseline and the run's best"));
  setHasData(false);
}

void ComparisonPlot::setComparison(const Comparison& comparison) {
  comparison_ = comparison;
  QList<QwtText> titles;
  QStringList warnings;
  for (std::size_t d = 0; d < comparison.columns.size(); ++d) {
    const bool worse = worseThanBaseline(comparison, d);
    titles.push_back(
        QwtText(worse ? tr("%1 (\u26a0 worse than the baseline)").arg(comparison.columns[d].label)
                      : comparison.columns[d].label));
    auto* symbol = new QwtColumnSymbol(QwtColumnSymbol::Box);
    symbol->setFrameStyle(QwtColumnSymbol::Plain);
    symbol->setLineWidth(worse ? 2 : 1);
    QPalette palette(colourOf(d));
    if (worse) {  // hatched, framed in red
      palette.setBrush(QPalette::Window, QBrush(colourOf(d), Qt::BDiagPattern));
      palette.setColor(QPalette::Dark, kWarningColour);  // the frame (Qwt's Plain box)
      palette.setColor(QPalette::Shadow, kWarningColour);
      warnings << worseThanBaselineText(comparison, d);
    }
    symbol->setPalette(palette);
    chart_->setSymbol(static_cast<int>(d), symbol);
  }
  QwtText footer(warnings.join(QLatin1Char('\n')));
  footer.setColor(kWarningColour);
  footer.setRenderFlags(Qt::AlignCenter | Qt::TextWordWrap);
  setFooter(footer);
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
  setHasData(true);
  markDirty();
}

QString ComparisonPlot::csv() const {
  // The 4/rev amplitudes normalised as the engine does: forces by the steady thrust T, moments
  // by the steady torque Q.
  QString out = QStringLiteral("design,converged");
  for (std::size_t i = 0; i < loads::kLoadNames.size(); ++i) {
    out += QStringLiteral(",%1 (%2)")
               .arg(QString::fromLatin1(loads::kLoadNames[i]),
                    i < loads::kMx ? QStringLiteral("/T") : QStringLiteral("/Q"));
  }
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
