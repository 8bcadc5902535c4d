#pragma once
// TipVortexPlot: the free wake's tip vortices of one evaluated design (Explore tab, "Free-wake
// tip vortices"), the same geometry as `rotorstudio-cli evaluate --wake-geometry` writes
// (Evaluation::wake.geometry), every blade's vortex at the instant the reference blade is at
// psi = 0 (inflow::bladeTipVortices), each blade in its own colour, with the rotor disk's outline.
// Two views: from above (x-y) and from the side (x-z), in the hub frame (R; x aft, y to
// starboard, z up), one R as long on both axes. Shows nothing, saying why, until a free-wake
// evaluation is set.
#include <QString>

#include <vector>

#include "rotorstudio/inflow/free_wake.hpp"
#include "rotorstudio/ui/live_plot.hpp"

class QwtPlotCurve;
class QwtPlotRescaler;

namespace rotorstudio::ui {

// The free wake of an evaluated design: its label, its tip vortex and the rotor's blade count;
// `inflow` names the inflow model evaluated (a geometry only with the free wake).
struct DesignWake {
  QString label;
  QString inflow;  // "Linear (Drees)", "Free vortex wake", ...; empty: nothing evaluated
  inflow::TipVortexGeometry geometry;
  int blades = 0;
  bool empty() const { return geometry.empty(); }
};

class TipVortexPlot : public LivePlot {
  Q_OBJECT

 public:
  enum class View { Top, Side };  // x-y, x-z
  explicit TipVortexPlot(View view, QWidget* parent = nullptr);

  void setWake(const DesignWake& wake);
  View view() const { return view_; }
  // One per blade, blade 1 (the reference blade) first.
  const std::vector<QwtPlotCurve*>& bladeCurves() const { return blades_; }
  const QwtPlotCurve* diskOutline() const { return disk_; }

  // blade,age_deg,x_over_R,y_over_R,z_over_R,far: every marker of every blade's vortex.
  QString csv() const override;

 private:
  View view_;
  DesignWake wake_;
  std::vector<QwtPlotCurve*> blades_;
  QwtPlotCurve* disk_ = nullptr;
  QwtPlotRescaler* rescaler_ = nullptr;  // equal lengths on both axes, the wake in view
};

}  // namespace rotorstudio::ui
