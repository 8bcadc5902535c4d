#pragma once
// AzimuthPlot: quantities over one revolution (psi in degrees), the baseline design's dashed and
// the current best design's solid, one colour per quantity. Which quantities it shows is given
// as channels: the blade tip response (flap, lag, torsion) and the fixed-frame hub loads (Fz,
// Mx, My) are two AzimuthPlots.
#include <vector>

#include "rotorstudio/ui/live_plot.hpp"
#include "rotorstudio/ui/run_snapshot.hpp"

class QwtPlotCurve;

namespace rotorstudio::ui {

struct AzimuthChannel {
  QString name;                                  // legend, e.g. "flap w/R"
  QString key;                                   // CSV column, e.g. "flap" ("flap baseline (w/R)")
  QString unit;                                  // CSV unit, e.g. "w/R", "m0 Omega^2 R^2"
  std::vector<double> AzimuthResponse::*series;  // the values over psi
  QwtAxisId axis = QwtAxis::YLeft;               // left or right axis (different magnitudes)
  QColor colour;
};

class AzimuthPlot : public LivePlot {
  Q_OBJECT

 public:
  AzimuthPlot(const QString& title, std::vector<AzimuthChannel> channels,
              QWidget* parent = nullptr);

  // The two designs to compare; an empty response shows no curve for it.
  void setResponses(const AzimuthResponse& baseline, const AzimuthResponse& best);
  void clear();

  const AzimuthResponse& baseline() const { return baseline_; }
  const AzimuthResponse& best() const { return best_; }
  // The curves of channel k: baseline and best.
  const QwtPlotCurve* baselineCurve(std::size_t k) const { return baseline_curves_.at(k); }
  const QwtPlotCurve* bestCurve(std::size_t k) const { return best_curves_.at(k); }
  std::size_t channelCount() const { return channels_.size(); }

  QString csv() const override;

 private:
  std::vector<AzimuthChannel> channels_;
  std::vector<QwtPlotCurve*> baseline_curves_, best_curves_;
  AzimuthResponse baseline_, best_;
};

// The two azimuth plots of the main window.
AzimuthPlot* makeTipResponsePlot(QWidget* parent = nullptr);
AzimuthPlot* makeHubLoadPlot(QWidget* parent = nullptr);

}  // namespace rotorstudio::ui
