// Grouped bar charts: QwtPlotMultiBarChart, one group per category, one coloured bar per series.

#include <qwt_column_symbol.h>
#include <qwt_plot.h>
#include <qwt_plot_marker.h>
#include <qwt_plot_multi_barchart.h>
#include <qwt_scale_draw.h>
#include <qwt_series_data.h>
#include <qwt_text.h>

#include <QStringList>

#include <algorithm>
#include <cmath>

#include "plot_style.hpp"
#include "rotorstudio/report/report_plots.hpp"

namespace rotorstudio::report {

namespace {

constexpr const char* kKind = "bar chart";

// The bottom axis labels group i with category i and nothing else.
class CategoryScaleDraw : public QwtScaleDraw {
 public:
  explicit CategoryScaleDraw(QStringList names) : names_(std::move(names)) {}
  QwtText label(double value) const override {
    const long index = std::lround(value);
    if (std::abs(value - static_cast<double>(index)) > 1e-6 || index < 0 ||
        index >= static_cast<long>(names_.size()))
      return {};
    return QwtText(names_[static_cast<qsizetype>(index)]);
  }

 private:
  QStringList names_;
};

void validate(const BarChart& chart, int width, int height) {
  detail::checkImageSize(kKind, chart.title, width, height);
  if (chart.categories.empty())
    detail::invalid(kKind, chart.title, "no categories");
  if (chart.series.empty())
    detail::invalid(kKind, chart.title, "no series");
  if (chart.values.size() != chart.series.size())
    detail::invalid(kKind, chart.title,
                    "values has " + std::to_string(chart.values.size()) + " rows but there are " +
                        std::to_string(chart.series.size()) + " series");
  for (std::size_t s = 0; s < chart.series.size(); ++s) {
    const std::string what = "series '" + chart.series[s] + "'";
    if (chart.values[s].size() != chart.categories.size())
      detail::invalid(kKind, chart.title,
                      what + " has " + std::to_string(chart.values[s].size()) +
                          " values but there are " + std::to_string(chart.categories.size()) +
                          " categories");
    detail::checkFinite(kKind, chart.title, what, chart.values[s]);
  }
}

}  // namespace

void renderPng(const BarChart& chart, const std::string& path, int width, int height) {
  validate(chart, width, height);
  const OffscreenSession session;
  QwtPlot plot;
  detail::styleFrame(plot, chart.title, chart.x_label, chart.y_label);

  QStringList names;
  for (const std::string& name : chart.categories)
    names.push_back(detail::qs(name));
  const auto groups = static_cast<double>(chart.categories.size());
  plot.setAxisScaleDraw(QwtAxis::XBottom, new CategoryScaleDraw(names));
  plot.setAxisScale(QwtAxis::XBottom, -0.5, groups - 0.5, 1.0);
  plot.setAxisMaxMinor(QwtAxis::XBottom, 0);

  auto* bars = new QwtPlotMultiBarChart;  // owned by the plot once attached
  bars->setStyle(QwtPlotMultiBarChart::Grouped);
  bars->setLayoutPolicy(QwtPlotAbstractBarChart::ScaleSamplesToAxes);
  bars->setLayoutHint(0.8);  // of the distance between two groups
  bars->setSpacing(0);
  bars->setBaseline(0.0);
  bars->setItemAttribute(QwtPlotItem::Legend, true);
  QList<QwtText> titles;
  for (std::size_t s = 0; s < chart.series.size(); ++s) {
    titles.push_back(QwtText(detail::qs(chart.series[s])));
    auto* symbol = new QwtColumnSymbol(QwtColumnSymbol::Box);
    symbol->setFrameStyle(QwtColumnSymbol::Plain);
    symbol->setLineWidth(1);
    symbol->setPalette(QPalette(detail::seriesColour(s)));
    bars->setSymbol(static_cast<int>(s), symbol);
  }
  bars->setBarTitles(titles);

  double low = 0.0, high = 0.0;
  QVector<QwtSetSample> samples;
  for (std::size_t c = 0; c < chart.categories.size(); ++c) {
    QVector<double> set;
    for (const std::vector<double>& row : chart.values) {
      set.push_back(row[c]);
      low = std::min(low, row[c]);
      high = std::max(high, row[c]);
    }
    samples.push_back(QwtSetSample(static_cast<double>(c), set));
  }
  bars->setSamples(samples);
  bars->attach(&plot);

  // Zero always in view, 10 % of the range as room beyond the longest bars.
  const double span = high - low > 0.0 ? high - low : 1.0;
  const double pad = 0.1 * span;
  plot.setAxisScale(QwtAxis::YLeft, low < 0.0 ? low - pad : 0.0, high > 0.0 ? high + pad : pad);

  auto* zero = new QwtPlotMarker;
  zero->setLineStyle(QwtPlotMarker::HLine);
  zero->setLinePen(Qt::black, 1.0);
  zero->setYValue(0.0);
  zero->setZ(bars->z() + 1.0);
  zero->attach(&plot);

  detail::writePng(plot, path, width, height);
}

}  // namespace rotorstudio::report
