// The live plots: updates only mark a plot dirty and the refresher redraws it once per tick;
// curves skip non-finite values; bars are named after the loads; images (PNG, SVG, PDF) and CSV
// exports; the status bar's progress texts; responses converted to degrees.
#include <qwt_plot_barchart.h>
#include <qwt_plot_curve.h>
#include <qwt_scale_draw.h>
#include <qwt_text.h>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QtTest>

#include <limits>
#include <numbers>

#include "rotorstudio/ui/azimuth_degrees.hpp"
#include "rotorstudio/ui/azimuth_plot.hpp"
#include "rotorstudio/ui/convergence_plot.hpp"
#include "rotorstudio/ui/image_export_dialog.hpp"
#include "rotorstudio/ui/plot_refresher.hpp"
#include "rotorstudio/ui/progress_text.hpp"
#include "rotorstudio/ui/reduction_plot.hpp"

using namespace rotorstudio::ui;

namespace {

AzimuthResponse ramp(double scale) {
  AzimuthResponse r;
  for (int i = 0; i < 4; ++i) {
    const double v = scale * i;
    r.psi_deg.push_back(90.0 * i);
    for (auto* series : {&r.flap, &r.lag, &r.torsion_deg, &r.Fz, &r.Mx, &r.My})
      series->push_back(v);
  }
  return r;
}

}  // namespace

class TestLivePlots : public QObject {
  Q_OBJECT

 private slots:
  void updatesAreCoalescedIntoOneRedrawPerTick() {
    ConvergencePlot plot;
    PlotRefresher refresher(nullptr, 1'000'000);  // ticks only when asked
    refresher.add(&plot);
    refresher.refresh();
    const int before = plot.replotCount();
    for (int g = 0; g < 20; ++g)
      plot.append({g, 1.0 / (g + 1), 2.0 / (g + 1)});
    QVERIFY(plot.isDirty());
    QCOMPARE(plot.replotCount(), before);
    QCOMPARE(refresher.refresh(), 1);
    QCOMPARE(plot.replotCount(), before + 1);
    QCOMPARE(refresher.refresh(), 0);  // nothing changed
    QCOMPARE(plot.replotCount(), before + 1);
    QCOMPARE(plot.bestCurve()->dataSize(), std::size_t{20});
  }

  void theTimerRedrawsADirtyPlot() {
    ReductionPlot plot;
    PlotRefresher refresher(nullptr, 20);
    refresher.add(&plot);
    QTRY_VERIFY(!plot.isDirty());
    const int before = plot.replotCount();
    plot.setReductions({1, 2, 3, 4, 5, 6});
    QTRY_COMPARE(plot.replotCount(), before + 1);
  }

  void convergenceSkipsNonFiniteAndReplacesReplayedGenerations() {
    ConvergencePlot plot;
    const double inf = std::numeric_limits<double>::infinity();
    plot.append({0, 2.0, inf});
    plot.append({1, 1.5, 1.8});
    plot.append({1, 1.4, 1.7});  // a replayed generation 1
    QCOMPARE(plot.points().size(), std::size_t{2});
    QCOMPARE(plot.bestCurve()->dataSize(), std::size_t{2});
    QCOMPARE(plot.meanCurve()->dataSize(), std::size_t{1});
    QCOMPARE(plot.bestCurve()->sample(1).y(), 1.4);
    QCOMPARE(plot.csv(), QStringLiteral("generation,best,mean\n0,2,inf\n1,1.4,1.7\n"));
    plot.clear();
    QCOMPARE(plot.bestCurve()->dataSize(), std::size_t{0});
  }

  void barsAreNamedAfterTheLoads() {
    ReductionPlot plot;
    QCOMPARE(plot.chart()->dataSize(), std::size_t{0});
    plot.setReductions({10.0, -5.0, 20.0, 0.0, 3.0, -1.0});
    QCOMPARE(plot.chart()->dataSize(), std::size_t{6});
    QCOMPARE(plot.chart()->sample(2).y(), 20.0);
    const QwtScaleDraw* axis = plot.axisScaleDraw(QwtAxis::XBottom);
    QCOMPARE(axis->label(0.0).text(), QStringLiteral("Fx"));
    QCOMPARE(axis->label(5.0).text(), QStringLiteral("Mz"));
    QVERIFY(axis->label(0.5).isEmpty());
    QVERIFY(plot.csv().startsWith(QStringLiteral("load,reduction_percent\nFx,10\nFy,-5\n")));
  }

  void azimuthPlotsCompareBaselineAndBest() {
    AzimuthPlot* plot = makeHubLoadPlot();
    plot->setResponses(ramp(1.0), ramp(0.5));
    QCOMPARE(plot->baselineCurve(0)->dataSize(), std::size_t{4});
    QCOMPARE(plot->bestCurve(2)->sample(3).y(), 1.5);
    QCOMPARE(plot->bestCurve(2)->sample(3).x(), 270.0);
    const QStringList lines = plot->csv().split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), 5);
    QCOMPARE(lines[0],
             QStringLiteral("psi_deg,Fz baseline (m0 Omega^2 R^2),Fz best (m0 Omega^2 "
                            "R^2),Mx baseline (m0 Omega^2 R^3),Mx best (m0 Omega^2 "
                            "R^3),My baseline (m0 Omega^2 R^3),My best (m0 Omega^2 R^3)"));
    QCOMPARE(lines[2], QStringLiteral("90,1,0.5,1,0.5,1,0.5"));
    // Each axis names its unit (model units of force and moment).
    QVERIFY(plot->axisTitle(QwtAxis::YLeft).text().endsWith(QStringLiteral("\u00b2R\u00b2)")));
    QVERIFY(plot->axisTitle(QwtAxis::YRight).text().endsWith(QStringLiteral("\u00b2R\u00b3)")));
    plot->clear();
    QCOMPARE(plot->bestCurve(0)->dataSize(), std::size_t{0});
    delete plot;
  }

  // Before any data: a centred text, and no axis scaled to nothing (Qwt's 0-1000); fixed axes
  // (azimuth 0-360 deg) stay. With data the axes come back.
  void emptyPlotsSayWhyInsteadOfShowingMeaninglessAxes() {
    ConvergencePlot convergence;
    QVERIFY(convergence.isEmptyShown());
    QVERIFY(!convergence.isAxisVisible(QwtAxis::YLeft));
    convergence.append({0, 1.0, 1.2});
    QVERIFY(!convergence.isEmptyShown());
    QVERIFY(convergence.isAxisVisible(QwtAxis::YLeft));
    convergence.clear();
    QVERIFY(convergence.isEmptyShown());
    AzimuthPlot* hub = makeHubLoadPlot();
    QVERIFY(hub->isEmptyShown());
    QVERIFY(!hub->isAxisVisible(QwtAxis::YLeft) && !hub->isAxisVisible(QwtAxis::YRight));
    QVERIFY(hub->isAxisVisible(QwtAxis::XBottom));
    hub->setResponses(ramp(1.0), {});
    QVERIFY(!hub->isEmptyShown());
    QVERIFY(hub->isAxisVisible(QwtAxis::YLeft) && hub->isAxisVisible(QwtAxis::YRight));
    delete hub;
  }

  // A failed candidate's NaN or infinite values are never drawn.
  void nonFiniteValuesAreNotPlotted() {
    AzimuthPlot* tip = makeTipResponsePlot();
    AzimuthResponse diverged = ramp(1.0);
    diverged.flap[2] = std::numeric_limits<double>::quiet_NaN();
    diverged.flap[3] = std::numeric_limits<double>::infinity();
    tip->setResponses(ramp(1.0), diverged);
    QCOMPARE(tip->baselineCurve(0)->dataSize(), std::size_t{4});
    QCOMPARE(tip->bestCurve(0)->dataSize(), std::size_t{2});
    delete tip;
  }

  // Shortest round-trip numbers, and azimuths free of the radian conversion's rounding.
  void csvNumbersAreShortAndAzimuthsExact() {
    QCOMPARE(csvNumber(15.0), QStringLiteral("15"));
    QCOMPARE(csvNumber(0.1), QStringLiteral("0.1"));
    QCOMPARE(csvNumber(-std::numeric_limits<double>::infinity()), QStringLiteral("-inf"));
    QCOMPARE(csvNumber(1.0 / 3.0).toDouble(), 1.0 / 3.0);
    const double step = 2.0 * std::numbers::pi / 24.0;
    QVERIFY(step * (180.0 / std::numbers::pi) != 15.0);  // what the plain conversion gives
    QCOMPARE(azimuthDegrees(step), 15.0);
    rotorstudio::aeroelastic::Evaluation e;
    e.psi = {0.0, step};
    e.tip_flap = e.tip_lag = e.tip_torsion = {0.0, 0.0};
    e.hub_loads = {{1, 2, 3, 4, 5, 6}, {6, 5, 4, 3, 2, 1}};
    AzimuthPlot* hub = makeHubLoadPlot();
    hub->setResponses(azimuthResponse(e), {});
    QVERIFY(hub->csv().split(QLatin1Char('\n'))[2].startsWith(QStringLiteral("15,")));
    delete hub;
  }

  // The image has the size and resolution asked (1200 x 750 px at 300 dpi) and the title given,
  // prefilled with what the plot shows.
  void imagesAreExportedAtTheSizeAsked() {
    QTemporaryDir dir;
    ConvergencePlot plot;
    plot.append({0, 1.0, 1.2});
    plot.setSubject(QStringLiteral("min-max objective; run 3, best design"));
    ImageExport how = plot.defaultExport();
    QCOMPARE(how.dpi, 300);
    QVERIFY(how.title.startsWith(QStringLiteral("GA convergence")));
    QVERIFY(how.title.contains(QStringLiteral("run 3, best design")));
    how.size_mm = ImageExport::millimetres(QSizeF(1200, 750), 300);
    const QString path = dir.filePath(QStringLiteral("convergence.png"));
    QCOMPARE(plot.exportImage(path, how), QString());
    const QImage image(path);
    QCOMPARE(image.size(), QSize(1200, 750));
    QCOMPARE(std::lround(image.dotsPerMeterX() * 0.0254), 300L);
    QCOMPARE(plot.title().text(), QStringLiteral("GA convergence"));  // the plot keeps its own
  }

  void theExportDialogConvertsUnits() {
    ImageExport initial;
    initial.title = QStringLiteral("Fan plot \u2014 run 2");
    ImageExportDialog dialog(initial);
    QCOMPARE(dialog.dpiBox()->value(), 300);
    QCOMPARE(dialog.widthBox()->value(), 160.0);
    dialog.unitBox()->setCurrentIndex(1);          // px
    QCOMPARE(dialog.widthBox()->value(), 1890.0);  // 160 mm at 300 dpi
    dialog.widthBox()->setValue(1200.0);
    dialog.dpiBox()->setValue(600);  // pixels stay pixels
    QCOMPARE(dialog.widthBox()->value(), 1200.0);
    const ImageExport e = dialog.settings();
    QCOMPARE(e.dpi, 600);
    QVERIFY(std::abs(e.pixels().width() - 1200.0) < 1e-9);
    QCOMPARE(e.title, initial.title);
    dialog.unitBox()->setCurrentIndex(0);  // mm
    QVERIFY(std::abs(dialog.widthBox()->value() - 50.8) < 0.05);
  }

  void exportsImagesAndData() {
    QTemporaryDir dir;
    AzimuthPlot* plot = makeTipResponsePlot();
    plot->setResponses(ramp(0.01), ramp(0.02));
    for (const char* suffix : {"png", "svg", "pdf"}) {
      const QString path = dir.filePath(QStringLiteral("tip.") + QLatin1String(suffix));
      QCOMPARE(plot->exportImage(path), QString());
      QVERIFY2(QFileInfo(path).size() > 500, qPrintable(path));
    }
    const QString csv = dir.filePath(QStringLiteral("tip.csv"));
    QCOMPARE(plot->exportCsv(csv), QString());
    QFile file(csv);
    QVERIFY(file.open(QIODevice::ReadOnly));
    QCOMPARE(QString::fromUtf8(file.readAll()), plot->csv());
    QVERIFY(plot->exportCsv(QStringLiteral("/nonexistent-dir/x.csv"))
                .contains(QStringLiteral("/nonexistent-dir/x.csv")));
    delete plot;
  }

  // The time left comes from this run's measured candidate times, not from the wall time since
  // the start (which holds the baseline's cold evaluation): nothing timed yet, no estimate.
  void progressTexts() {
    RunSnapshot s;
    s.generation = 2;
    s.generations = 8;
    s.evaluations = 28;
    s.total_evaluations = 100;
    s.computed = 28;
    s.wall_s = 14.0;
    QCOMPARE(progressText(s).remaining, QStringLiteral("time left: estimating\u2026"));
    QCOMPARE(startingText().remaining, progressText(s).remaining);
    rotorstudio::study::DesignResult baseline, candidate;
    baseline.design = {1.0, 1.0, 1.0, 1.0};
    baseline.wall_ms = 1700.0;  // cold: left out
    candidate.design = {1.1, 1.0, 1.0, 1.0};
    candidate.wall_ms = 1000.0;
    s.timing.add({baseline, candidate, candidate}, baseline.design);
    QCOMPARE(s.timing.count, std::size_t{2});
    s.parallel = 2;
    const ProgressText t = progressText(s);
    QCOMPARE(t.generation, QStringLiteral("generation 2 of 8"));
    QCOMPARE(t.rate, QStringLiteral("2.0 evaluations/s"));
    QCOMPARE(t.remaining, QStringLiteral("about 36 s left"));  // 72 left x 1 s over 2 at once
    s.evaluations = 100;
    QCOMPARE(progressText(s).remaining, QStringLiteral("finishing"));
    QCOMPARE(durationText(185.0), QStringLiteral("3 min 05 s"));
    QCOMPARE(durationText(7800.0), QStringLiteral("2 h 10 min"));
  }

  void responsesAreShownInDegrees() {
    rotorstudio::aeroelastic::Evaluation e;
    e.psi = {0.0, std::numbers::pi};
    e.tip_flap = {0.01, 0.02};
    e.tip_lag = {-0.01, -0.02};
    e.tip_torsion = {std::numbers::pi / 180.0, 0.0};
    e.hub_loads = {{1, 2, 3, 4, 5, 6}, {6, 5, 4, 3, 2, 1}};
    const AzimuthResponse r = azimuthResponse(e);
    QCOMPARE(r.psi_deg[1], 180.0);
    QCOMPARE(r.torsion_deg[0], 1.0);
    QCOMPARE(r.Fz, (std::vector<double>{3, 4}));
    QCOMPARE(r.Mx, (std::vector<double>{4, 3}));
    QCOMPARE(r.My, (std::vector<double>{5, 2}));
    QCOMPARE(r.flap, e.tip_flap);
  }
};

QTEST_MAIN(TestLivePlots)
#include "test_live_plots.moc"
