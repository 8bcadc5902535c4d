#pragma once
// LoadNameScaleDraw: a bottom axis whose integer ticks 0..5 are labelled with the names of the
// six hub loads (Fx, Fy, Fz, Mx, My, Mz), for bar charts with one group of bars per load.
#include <qwt_scale_draw.h>
#include <qwt_text.h>

class QwtPlot;

namespace rotorstudio::ui {

class LoadNameScaleDraw : public QwtScaleDraw {
 public:
  QwtText label(double value) const override;
};

// Makes the bottom axis of `plot` the six loads: their names at 0..5, no minor ticks, and half a
// group of room at either end.
void setLoadNameAxis(QwtPlot& plot);

}  // namespace rotorstudio::ui
