// The design-variables plot (best design per generation over the baseline) and the fan plot
// (blade mode frequencies against rotor speed, computed in the background): their data, a
// replayed generation replacing the stored one, a burst of requests costing at most one extra
// sweep, a design the blade model refuses shown as a message, and image and CSV exports.
#include <qwt_plot_curve.h>
#include <qwt_text.h>

#include <QFileInfo>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include "rotorstudio/model/design_vector.hpp"
#include "rotorstudio/ui/design_plot.hpp"
#include "rotorstudio/ui/fan_plot.hpp"
#include "short_study.hpp"

using namespace rotorstudio::ui;

namespace {

constexpr int kSweepTimeoutMs = 20'000;

void expectExports(LivePlot& plot, const QString& base) {
  QTemporaryDir dir;
  for (const char* suffix : {"png", "svg", "pdf"}) {
    const QString path = dir.filePath(base + QLatin1Char('.') + QLatin1String(suffix));
    QCOMPARE(plot.exportImage(path), QString());
    QVERIFY2(QFileInfo(path).size() > 500, qPrintable(path));
  }
  QCOMPARE(plot.exportCsv(dir.filePath(base + QStringLiteral(".csv"))), QString());
}

}  // namespace

class TestDesignFanPlots : public QObject {
  Q_OBJECT

 private slots:
  void designsAreShownOverTheBaseline() {
    DesignPlot plot;
    const std::array<double, 4> baseline{0.01, 0.02, 0.005, 1.0};
    plot.append(designPoint(0, {0.012, 0.02, 0.004, 0.9}, baseline));
    plot.append(designPoint(1, {0.013, 0.021, 0.004, 0.8}, baseline));
    QCOMPARE(plot.curve(0)->dataSize(), std::size_t{2});
    QCOMPARE(plot.curve(0)->sample(0).y(), 1.2);
    QCOMPARE(plot.curve(3)->sample(1).y(), 0.8);
    plot.append(designPoint(1, {0.011, 0.02, 0.005, 1.0}, baseline));  // replayed generation 1
    QCOMPARE(plot.points().size(), std::size_t{2});
    QCOMPARE(plot.curve(0)->sample(1).y(), 1.1);
    const QStringList lines = plot.csv().split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), 3);
    QCOMPARE(lines[0], QStringLiteral("generation,EIy_ratio,EIz_ratio,GJ_ratio,mass_ratio"));
    QCOMPARE(lines[2].section(QLatin1Char(','), 1, 1).toDouble(), 0.011 / 0.01);
    expectExports(plot, QStringLiteral("design"));
    plot.clear();
    QCOMPARE(plot.curve(0)->dataSize(), std::size_t{0});
  }

  void theFanPlotSweepsTheRotorSpeed() {
    FanPlot plot;
    QSignalSpy computed(&plot, &FanPlot::computed);
    const auto rotor = rotorstudio::ui::testing::shortStudy(4, 1).rotor;
    plot.showDesign(rotor, rotorstudio::model::baselineDesign(rotor), QStringLiteral("baseline"));
    QVERIFY(plot.isComputing());  // in the background: showDesign returned at once
    QVERIFY(computed.wait(kSweepTimeoutMs));
    QVERIFY(!plot.isComputing());
    QCOMPARE(plot.error(), QString());
    QCOMPARE(plot.points().size(), std::size_t{21});  // 0.2 to 1.2 in steps of 0.05
    QCOMPARE(plot.points().front().omega_ratio, 0.2);
    QCOMPARE(plot.modeCurveCount(), static_cast<std::size_t>(rotor.analysis.modes));
    for (const auto& p : plot.points()) {
      for (std::size_t m = 1; m < p.frequencies.size(); ++m)
        QVERIFY(p.frequencies[m] >= p.frequencies[m - 1]);
    }
    QVERIFY(plot.title().text().contains(QStringLiteral("baseline")));
    const QStringList lines = plot.csv().split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), 22);
    // Each mode's column says its kind (at the nominal speed), as the curves' colours do.
    QVERIFY2(lines[0].startsWith(QStringLiteral("omega_ratio,mode1_")), qPrintable(lines[0]));
    for (const char* kind : {"_flap_", "_lag_", "_torsion_"})
      QVERIFY2(lines[0].contains(QLatin1String(kind)), kind);
    expectExports(plot, QStringLiteral("fan"));
  }

  void aBurstOfRequestsEndsWithTheLast() {
    FanPlot plot;
    QSignalSpy computed(&plot, &FanPlot::computed);
    const auto rotor = rotorstudio::ui::testing::shortStudy(4, 1).rotor;
    const auto baseline = rotorstudio::model::baselineDesign(rotor);
    for (int i = 1; i <= 5; ++i) {
      auto design = baseline;
      design.EIy *= 1.0 + 0.1 * i;
      plot.showDesign(rotor, design, QStringLiteral("request %1").arg(i));
    }
    QTRY_VERIFY_WITH_TIMEOUT(!plot.isComputing(), kSweepTimeoutMs);
    QCOMPARE(computed.count(), 2);  // the first, then the last waiting one
    // The title names the design shown: its label and the design over the baseline.
    QCOMPARE(plot.title().text(),
             QStringLiteral("Fan plot: request 5 (EIy 1.50, EIz 1.00, GJ 1.00, mass 1.00 \u00d7 "
                            "baseline)"));
  }

  void aRefusedDesignIsAMessage() {
    FanPlot plot;
    QSignalSpy computed(&plot, &FanPlot::computed);
    const auto rotor = rotorstudio::ui::testing::shortStudy(4, 1).rotor;
    auto design = rotorstudio::model::baselineDesign(rotor);
    design.GJ = -1.0;
    plot.showDesign(rotor, design, QStringLiteral("bad"));
    QVERIFY(computed.wait(kSweepTimeoutMs));
    QVERIFY2(plot.error().contains(QStringLiteral("GJ")), qPrintable(plot.error()));
    QCOMPARE(plot.footer().text(), plot.error());
    QVERIFY(plot.points().empty());
    QCOMPARE(plot.modeCurveCount(), std::size_t{0});
  }
};

QTEST_MAIN(TestDesignFanPlots)
#include "test_design_fan_plots.moc"
