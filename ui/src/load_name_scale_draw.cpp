#include "rotorstudio/ui/load_name_scale_draw.hpp"

#include <qwt_plot.h>

#include <cmath>

#include "rotorstudio/loads/load_vector.hpp"

namespace rotorstudio::ui {

QwtText LoadNameScaleDraw::label(double value) const {
  const long index = std::lround(value);
  if (std::abs(value - static_cast<double>(index)) > 1e-6 || index < 0 || index > 5)
    return {};
  return QwtText(QString::fromLatin1(loads::kLoadNames[static_cast<std::size_t>(index)]));
}

void setLoadNameAxis(QwtPlot& plot) {
  plot.setAxisScaleDraw(QwtAxis::XBottom, new LoadNameScaleDraw);
  plot.setAxisScale(QwtAxis::XBottom, -0.5, 5.5, 1.0);
  plot.setAxisMaxMinor(QwtAxis::XBottom, 0);
}

}  // namespace rotorstudio::ui
