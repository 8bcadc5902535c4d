#pragma once
// SweepPlot: 4/rev hub loads against the swept flight condition (advance ratio or CT/sigma), the
// plot engineers draw first for vibration. One curve per design and per shown load (the six
// fixed-frame 4/rev loads, any of them shown): one colour per load, one line style and marker
// per design (the first, the baseline, dashed). Amplitudes normalised as the engine does: forces
// by the steady thrust T (left axis), moments by the steady torque Q (right axis). A point that
// did not converge is a gap in its curves, never a value, and the footer lists it.
#include <array>
#include <vector>

#include "rotorstudio/database/sweep_record.hpp"
#include "rotorstudio/ui/live_plot.hpp"

class QwtPlotCurve;

namespace rotorstudio::ui {

// The swept parameter as an axis names it: "advance ratio \u03bc (V / \u03a9R)", "thrust
// coefficient C_T/\u03c3"; and its symbol, "\u03bc" or "C_T/\u03c3".
QString sweepParameterTitle(study::SweepParameter parameter);
QString sweepParameterSymbol(study::SweepParameter parameter);

class SweepPlot : public LivePlot {
  Q_OBJECT

 public:
  explicit SweepPlot(QWidget* parent = nullptr);

  // The sweep drawn (replacing the one before); clear() draws none.
  void setSweep(const database::SweepRecord& sweep);
  void clear();
  const database::SweepRecord& sweep() const { return sweep_; }
  // Which of the six loads (Fx, Fy, Fz, Mx, My, Mz) have curves; all by default.
  void setShownLoads(const std::array<bool, 6>& shown);
  const std::array<bool, 6>& shownLoads() const { return shown_; }

  // The curve of design `curve` and load `load`, null when that load is not shown.
  const QwtPlotCurve* curve(std::size_t curve, std::size_t load) const;
  std::size_t curveCount() const { return curves_.size(); }
  // "design at mu 0.35" for every point that did not converge, in the sweep's order.
  QStringList failedPoints() const;

  // design,PARAMETER,converged,warm_started, the 4/rev amplitudes in model units
  // (Fx_4rev (m0 Omega^2 R^2) ... Mz_4rev (m0 Omega^2 R^3)) and normalised (Fx_4rev (/T) ...
  // Mz_4rev (/Q)), wall_ms, failure: one row per point, a failed one with empty loads.
  QString csv() const override;

 private:
  struct Drawn {
    std::size_t curve = 0, load = 0;
    QwtPlotCurve* item = nullptr;
  };
  void refresh();

  database::SweepRecord sweep_;
  std::array<bool, 6> shown_{true, true, true, true, true, true};
  std::vector<Drawn> curves_;
};

}  // namespace rotorstudio::ui
