// Line charts: one QwtPlotCurve per curve, solid or dashed, axes scaled to the data.

#include <qwt_plot.h>
#include <qwt_plot_curve.h>

#include <QPen>
#include <QSize>
#include <QVector>

#include "plot_style.hpp"
#include "rotorstudio/report/report_plots.hpp"

namespace rotorstudio::report {

namespace {

constexpr const char* kKind = "line chart";

void validate(const LineChart& chart, int width, int height) {
  detail::checkImageSize(kKind, chart.title, width, height);
  if (chart.curves.empty())
    detail::invalid(kKind, chart.title, "no curves");
  for (const Curve& curve : chart.curves) {
    const std::string what = "curve '" + curve.label + "'";
    if (curve.x.size() != curve.y.size())
      detail::invalid(kKind, chart.title,
                      what + " has " + std::to_string(curve.x.size()) + " x values but " +
                          std::to_string(curve.y.size()) + " y values");
    if (curve.x.empty())
      detail::invalid(kKind, chart.title, what + " has no points");
    detail::checkFinite(kKind, chart.title, what + " x", curve.x);
    detail::checkFinite(kKind, chart.title, what + " y", curve.y);
  }
}

}  // namespace

void renderPng(const LineChart& chart, const std::string& path, int width, int height) {
  validate(chart, width, height);
  const OffscreenSession session;
  QwtPlot plot;
  detail::styleFrame(plot, chart.title, chart.x_label, chart.y_label);

  for (std::size_t i = 0; i < chart.curves.size(); ++i) {
    const Curve& data = chart.curves[i];
    auto* curve = new QwtPlotCurve(detail::qs(data.label));  // owned by the plot once attached
    QPen pen(detail::seriesColour(i), 2.0, data.dashed ? Qt::DashLine : Qt::SolidLine);
    pen.setCapStyle(Qt::FlatCap);
    curve->setPen(pen);
    curve->setRenderHint(QwtPlotItem::RenderAntialiased, true);
    curve->setLegendAttribute(QwtPlotCurve::LegendShowLine, true);
    curve->setLegendIconSize(QSize(36, 10));  // long enough to show a dash pattern
    curve->setSamples(QVector<double>(data.x.begin(), data.x.end()),
                      QVector<double>(data.y.begin(), data.y.end()));
    curve->attach(&plot);
  }
  plot.setAxisAutoScale(QwtAxis::XBottom, true);
  plot.setAxisAutoScale(QwtAxis::YLeft, true);

  detail::writePng(plot, path, width, height);
}

}  // namespace rotorstudio::report
