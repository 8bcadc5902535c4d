// The live plots: updates only mark a plot dirty and the refresher redraws it once per tick;
// curves skip non-finite values; bars are named after the loads; images (PNG, SVG, PDF) and CSV
// exports; the status bar's progress texts; responses converted to degrees.
#include <qwt_plot_barchart.h>
#include <qwt_plot_curve.h>
#include <qwt_scale_draw.h>
#include <qwt_text.h>

#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QtTest>

#include <limits>
#include <numbers>

#include "rotorstudio/ui/azimuth_plot.hpp"
#include "rotorstudio/ui/convergence_plot.hpp"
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
    QCOMPARE(plot.csv(),
             QStringLiteral("generation,best,mean\n0,2,inf\n1,1.3999999999999999,1.7\n"));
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
    QCOMPARE(lines[0], QStringLiteral("psi_deg,Fz baseline,Fz best,Mx baseline,Mx best,My "
                                      "baseline,My best"));
    QCOMPARE(lines[2], QStringLiteral("90,1,0.5,1,0.5,1,0.5"));
    // Each axis names its unit (model units of force and moment).
    QVERIFY(plot->axisTitle(QwtAxis::YLeft).text().endsWith(QStringLiteral("\u00b2R\u00b2)")));
    QVERIFY(plot->axisTitle(QwtAxis::YRight).text().endsWith(QStringLiteral("\u00b2R\u00b3)")));
    plot->clear();
    QCOMPARE(plot->bestCurve(0)->dataSize(), std::size_t{0});
    delete plot;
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

  void progressTexts() {
    RunSnapshot s;
    s.generation = 2;
    s.generations = 8;
    s.evaluations = 28;
    s.total_evaluations = 100;
    s.computed = 28;
    s.wall_s = 14.0;
    const ProgressText t = progressText(s);
    QCOMPARE(t.generation, QStringLiteral("generation 2 of 8"));
    QCOMPARE(t.rate, QStringLiteral("2.0 evaluations/s"));
    QCOMPARE(t.remaining, QStringLiteral("about 36 s left"));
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
