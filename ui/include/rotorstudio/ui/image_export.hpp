#pragma once
// ImageExport: how a plot is exported as an image (LivePlot::exportImage): its size in
// millimetres, its resolution (what a PNG's pixel size follows from; SVG and PDF keep the size),
// and the title printed on it (the plot's own title when empty).
#include <QSizeF>
#include <QString>

namespace rotorstudio::ui {

struct ImageExport {
  static constexpr double kMillimetresPerInch = 25.4;

  QSizeF size_mm{160.0, 100.0};
  int dpi = 300;
  QString title;

  // The size in pixels at `dpi` (a PNG's), and the size in millimetres that gives `pixels`.
  QSizeF pixels() const { return size_mm * (dpi / kMillimetresPerInch); }
  static QSizeF millimetres(const QSizeF& pixels, int dpi) {
    return pixels * (kMillimetresPerInch / dpi);
  }
};

}  // namespace rotorstudio::ui
