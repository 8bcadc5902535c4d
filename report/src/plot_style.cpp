#include "plot_style.hpp"

#include <qwt_legend.h>
#include <qwt_plot.h>
#include <qwt_plot_grid.h>
#include <qwt_plot_layout.h>
#include <qwt_plot_renderer.h>
#include <qwt_text.h>

#include <QCoreApplication>
#include <QImage>
#include <QPainter>
#include <QThread>

#include <array>
#include <cmath>
#include <stdexcept>

namespace rotorstudio::report::detail {

void invalid(const char* kind, const std::string& title, const std::string& problem) {
  throw std::invalid_argument(std::string(kind) + " '" + title + "': " + problem);
}

void checkImageSize(const char* kind, const std::string& title, int width, int height) {
  if (width <= 0 || height <= 0)
    invalid(
        kind, title,
        "image size " + std::to_string(width) + "x" + std::to_string(height) + " is not positive");
}

void checkFinite(const char* kind, const std::string& title, const std::string& what,
                 const std::vector<double>& values) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i]))
      invalid(kind, title,
              what + " has a non-finite value (" + std::to_string(values[i]) + ") at index " +
                  std::to_string(i));
  }
}

QString qs(const std::string& text) {
  return QString::fromStdString(text);
}

QColor seriesColour(std::size_t index) {
  static constexpr std::array<QRgb, 10> kTab10 = {0x1f77b4, 0xff7f0e, 0x2ca02c, 0xd62728, 0x9467bd,
                                                  0x8c564b, 0xe377c2, 0x7f7f7f, 0xbcbd22, 0x17becf};
  return QColor::fromRgb(kTab10[index % kTab10.size()]);
}

void styleFrame(QwtPlot& plot, const std::string& title, const std::string& x_label,
                const std::string& y_label) {
  QPalette palette = plot.palette();
  palette.setColor(QPalette::Window, Qt::white);
  plot.setPalette(palette);
  plot.setAutoFillBackground(true);
  plot.setCanvasBackground(Qt::white);
  plot.setAutoReplot(false);
  plot.setContentsMargins(12, 10, 16, 8);
  plot.plotLayout()->setAlignCanvasToScales(true);  // axes meet at the canvas corners

  QwtText text(qs(title));
  QFont font = text.font();
  font.setPointSizeF(font.pointSizeF() * 1.3);
  font.setBold(true);
  text.setFont(font);
  plot.setTitle(text);
  if (!x_label.empty())
    plot.setAxisTitle(QwtAxis::XBottom, qs(x_label));
  if (!y_label.empty())
    plot.setAxisTitle(QwtAxis::YLeft, qs(y_label));

  auto* grid = new QwtPlotGrid;  // owned by the plot once attached
  grid->setMajorPen(QColor(210, 210, 210), 0.0, Qt::DotLine);
  grid->attach(&plot);
  // Below the canvas, so the legend never covers data.
  plot.insertLegend(new QwtLegend, QwtPlot::BottomLegend);
}

void writePng(QwtPlot& plot, const std::string& path, int width, int height) {
  const QCoreApplication* app = QCoreApplication::instance();
  if (app == nullptr || QThread::currentThread() != app->thread())
    throw std::runtime_error("report: cannot write " + path +
                             ": charts must be rendered on the QApplication's thread");
  plot.resize(width, height);
  plot.updateLegend();
  plot.replot();

  QImage image(width, height, QImage::Format_RGB32);
  image.fill(Qt::white);
  {
    QPainter painter(&image);
    QwtPlotRenderer renderer;
    renderer.setDiscardFlag(QwtPlotRenderer::DiscardBackground, false);
    renderer.setDiscardFlag(QwtPlotRenderer::DiscardCanvasFrame, true);
    renderer.render(&plot, &painter, QRectF(0.0, 0.0, width, height));
  }
  if (!image.save(qs(path), "PNG"))
    throw std::runtime_error("report: could not write the PNG file " + path);
}

}  // namespace rotorstudio::report::detail
