#pragma once
// FanPlot: the fan diagram of one design: the natural frequencies of the rotating blade's modes
// (per nominal rev, structure::fanSweep) against the rotor speed over its nominal value, from
// 0.2 to 1.2, one curve per mode coloured by its kind at the nominal speed (flap, lag, torsion,
// axial), with the 1/rev to 6/rev excitation lines. The frequency axis ends at 8/rev; higher
// modes are in the CSV.
//
// The sweep runs off the GUI thread (QtConcurrent, watched by a QFutureWatcher): showDesign
// returns at once, and the curves change when the sweep ends (computed()). A request made while
// a sweep runs waits, replacing any older waiting request, so a burst of edits costs at most one
// sweep more. An error (a design the blade model refuses, an eigenproblem that fails) is shown in
// the plot's footer instead of the curves.
#include <QFutureWatcher>
#include <QString>

#include <optional>
#include <vector>

#include "rotorstudio/model/design_vector.hpp"
#include "rotorstudio/structure/modes.hpp"
#include "rotorstudio/ui/live_plot.hpp"

class QwtPlotCurve;

namespace rotorstudio::ui {

class FanPlot : public LivePlot {
  Q_OBJECT

 public:
  static constexpr double kFrom = 0.2, kTo = 1.2, kStep = 0.05;

  explicit FanPlot(QWidget* parent = nullptr);
  // Waits for a sweep in flight (it holds copies only, but its result has nowhere to go).
  ~FanPlot() override;

  // The fan diagram of `rotor` with its blade scaled to `design`, titled with `label` ("best of
  // run 3") and the design over the rotor's baseline, once its sweep ends.
  void showDesign(const model::RotorSpec& rotor, const model::DesignVector& design,
                  const QString& label);
  // "Fan plot: best of run 3 (EIy 1.16, EIz 0.92, GJ 1.21, mass 0.92 x baseline)"; the label
  // alone for the baseline itself.
  static QString designTitle(const model::RotorSpec& rotor, const model::DesignVector& design,
                             const QString& label);
  bool isComputing() const { return busy_ || pending_.has_value(); }

  const std::vector<structure::FanPoint>& points() const { return points_; }
  const QString& error() const { return error_; }
  std::size_t modeCurveCount() const { return mode_curves_.size(); }

  QString csv() const override;

 signals:
  void computed();

 private:
  struct Request {
    model::RotorSpec rotor;
    model::DesignVector design;
    QString title;
  };
  struct Result {
    std::vector<structure::FanPoint> points;
    QString error;
  };
  static Result sweep(const Request& request);
  void start(Request request);
  void onFinished();
  void updateCurves();

  QFutureWatcher<Result>* watcher_ = nullptr;
  std::optional<Request> pending_;
  // From start() until its finished signal is handled (the future may have finished before
  // that; a request arriving in between waits, so each result is shown once, in order).
  bool busy_ = false;
  QString running_title_;
  std::vector<structure::FanPoint> points_;
  QString error_;
  std::vector<QwtPlotCurve*> mode_curves_;
};

}  // namespace rotorstudio::ui
