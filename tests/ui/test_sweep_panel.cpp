// The Sweep tab: a sweep runs in the background (start returns at once) and its points are the
// engine's flight sweep for the same rotor, design and range, and rotorstudio-cli sweep's; the
// progress says the points done and the time left; Cancel ends it after the point in progress; the
// plot draws one curve per design and shown load, a failed point as a gap that is listed, and
// exports the points as CSV with units.
#include <qwt_plot_curve.h>
#include <qwt_text.h>

#include <QCheckBox>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <fstream>

#include "coarse_study.hpp"
#include "rotorstudio/model/rotor_file.hpp"
#include "rotorstudio/ui/sweep_panel.hpp"
#include "rotorstudio/ui/sweep_plot.hpp"
#include "rotorstudio/ui/sweep_runner.hpp"

using namespace rotorstudio;
using namespace rotorstudio::ui;
using rotorstudio::ui::testing::coarseStudy;

namespace {

constexpr int kSweepTimeoutMs = 60'000;

database::SweepPointRecord point(double value, double scale, bool converged) {
  database::SweepPointRecord p;
  p.value = value;
  p.converged = converged;
  p.failure = converged ? "" : "the trim did not converge";
  if (converged) {
    p.amplitude = {1e-3 * scale, 2e-3, 3e-3, 4e-4, 5e-4, 6e-4};
    p.normalized = {0.01 * scale, 0.02, 0.03 * scale, 0.1, 0.2, 0.3 * scale};
  }
  p.wall_ms = 100.0;
  return p;
}

database::SweepRecord builtSweep() {
  database::SweepRecord s;
  s.parameter = study::SweepParameter::AdvanceRatio;
  s.model = "Linear (Drees) inflow, quasi-steady aerodynamics";
  s.curves.push_back({"baseline",
                      {1.0, 1.0, 1.0, 1.0},
                      {point(0.1, 1.0, true), point(0.2, 1.5, false), point(0.3, 2.0, true)}});
  s.curves.push_back({"hand design",
                      {1.1, 1.0, 1.0, 1.0},
                      {point(0.1, 0.8, true), point(0.2, 1.2, true), point(0.3, 1.6, true)}});
  return s;
}

// `rotorstudio-cli sweep --json` of `rotor` (written to a file) with `design` over `param`.
QJsonArray cliSweep(const model::RotorSpec& rotor, const model::DesignVector& design,
                    const QString& param, const QString& folder) {
  const QString file = folder + QStringLiteral("/coarse.rotor.json");
  std::ofstream(file.toStdString()) << model::writeRotor(rotor);
  QStringList values;
  for (const double v : design.asArray())
    values << QString::number(v, 'g', 17);
  QProcess cli;
  cli.start(
      QStringLiteral(ROTORSTUDIO_CLI),
      {QStringLiteral("sweep"), QStringLiteral("--rotor"), file, QStringLiteral("--design"),
       values.join(QLatin1Char(',')), QStringLiteral("--param"), param, QStringLiteral("--json")});
  if (!cli.waitForFinished(kSweepTimeoutMs) || cli.exitCode() != 0)
    return {};
  return QJsonDocument::fromJson(cli.readAllStandardOutput())
      .object()[QStringLiteral("points")]
      .toArray();
}

}  // namespace

class TestSweepPanel : public QObject {
  Q_OBJECT

 private slots:
  // Two designs over two advance ratios: the runner's points are the engine's flight sweep of
  // each design (bit for bit: the same function on the same inputs) and the CLI's.
  void theSweepRunsInTheBackgroundAndIsTheEngines() {
    const study::StudySpec s = coarseStudy();
    const QString param = QStringLiteral("advance_ratio=0.2:0.3:0.1");
    const study::SweepRange range = study::parseSweepRange(param.toStdString(), "test");
    auto stiffer = s.baseline().asArray();
    stiffer[0] *= 1.2;
    const auto design = model::DesignVector::fromArray(stiffer);
    SweepRunner runner;
    QSignalSpy points(&runner, &SweepRunner::pointComputed);
    QSignalSpy done(&runner, &SweepRunner::finished);
    database::SweepRecord sweep;
    connect(&runner, &SweepRunner::finished, this,
            [&sweep](const database::SweepRecord& r) { sweep = r; });
    const SweepRequest request{
        s.rotor,
        range,
        {{QStringLiteral("baseline"), s.baseline()}, {QStringLiteral("EIy +20 %"), design}}};
    QVERIFY(runner.start(request));
    QVERIFY(runner.isBusy());  // in the background: nothing computed yet
    QCOMPARE(points.count(), 0);
    QVERIFY(!runner.start(request));  // one sweep at a time
    QVERIFY(done.wait(kSweepTimeoutMs));
    QCOMPARE(points.count(), 4);
    QCOMPARE(points.last().at(2).toInt(), 4);  // done
    QCOMPARE(points.last().at(3).toInt(), 4);  // of all
    QCOMPARE(sweep.curves.size(), std::size_t{2});
    QCOMPARE(sweep.parameter, study::SweepParameter::AdvanceRatio);
    QVERIFY(QString::fromStdString(sweep.model).contains(QStringLiteral("Linear")));
    QCOMPARE(sweep.curves[1].label, std::string("EIy +20 %"));

    // The baseline's curve is the engine's flight sweep of the baseline.
    const std::vector<study::SweepPoint> engine =
        study::runFlightSweep(model::applyDesign(s.rotor, s.baseline(), "test"), range, {});
    QCOMPARE(sweep.curves[0].points.size(), engine.size());
    for (std::size_t k = 0; k < engine.size(); ++k) {
      const database::SweepPointRecord& p = sweep.curves[0].points[k];
      QVERIFY(p.converged && engine[k].evaluation.converged);
      QCOMPARE(p.value, engine[k].value);
      QCOMPARE(p.warm_started, engine[k].warm_started);
      QVERIFY(p.normalized == engine[k].evaluation.vibratory.normalized);
      QVERIFY(p.amplitude == engine[k].evaluation.vibratory.amplitude);
    }
    QVERIFY(sweep.curves[0].points[1].warm_started);  // from the point before

    // The other design's is what `rotorstudio-cli sweep --design` prints for it.
    QTemporaryDir folder;
    const QJsonArray cli = cliSweep(s.rotor, design, param, folder.path());
    QCOMPARE(cli.size(), 2);
    for (qsizetype k = 0; k < cli.size(); ++k) {
      const database::SweepPointRecord& p = sweep.curves[1].points[static_cast<std::size_t>(k)];
      const QJsonObject point = cli[k].toObject();
      QCOMPARE(p.value, point[QStringLiteral("advance_ratio")].toDouble());
      QCOMPARE(p.warm_started, point[QStringLiteral("warm_started")].toBool());
      const QJsonObject vibratory =
          point[QStringLiteral("hub_loads")].toObject()[QStringLiteral("vibratory")].toObject();
      for (std::size_t l = 0; l < 6; ++l) {
        const QJsonObject load = vibratory[QString::fromLatin1(loads::kLoadNames[l])].toObject();
        QCOMPARE(p.normalized[l], load[QStringLiteral("normalized")].toDouble());
        QCOMPARE(p.amplitude[l], load[QStringLiteral("amplitude")].toDouble());
      }
    }
  }

  // The panel's progress counts the points and estimates the time left from the points done;
  // Cancel ends the sweep after the point in progress, keeping the points done, not stored.
  void cancelEndsTheSweepAfterThePointInProgress() {
    SweepPanel panel([](QString*) { return std::optional(coarseStudy()); },
                     [] { return coarseStudy().baseline(); });
    panel.setRange(study::SweepParameter::AdvanceRatio, 0.1, 0.3, 0.1);
    panel.designBox(SweepPanel::kHandDesign)->setChecked(true);
    QVERIFY(!panel.designBox(SweepPanel::kRunBest)->isEnabled());  // no run shown
    QSignalSpy points(panel.runner(), &SweepRunner::pointComputed);
    QSignalSpy cancelled(panel.runner(), &SweepRunner::cancelled);
    QSignalSpy computed(&panel, &SweepPanel::computed);
    QVERIFY(panel.start());
    QCOMPARE(panel.progressText(), QStringLiteral("0 of 6 points, time left: estimating\u2026"));
    QVERIFY(!panel.runButton()->isEnabled());
    QVERIFY(panel.cancelButton()->isEnabled());
    QVERIFY(!panel.start());  // one at a time, said so
    QVERIFY(panel.message().contains(QStringLiteral("A sweep is going")));
    QVERIFY(points.wait(kSweepTimeoutMs));
    QVERIFY2(panel.progressText().startsWith(QStringLiteral("1 of 6 points, about ")),
             qPrintable(panel.progressText()));
    panel.cancel();
    QVERIFY(cancelled.wait(kSweepTimeoutMs));
    QVERIFY(points.count() < 6);
    QCOMPARE(computed.count(), 0);  // only a whole sweep is stored
    QVERIFY2(panel.message().startsWith(QStringLiteral("Cancelled after")),
             qPrintable(panel.message()));
    std::size_t shown = 0;
    for (const database::SweepCurveRecord& c : panel.plot()->sweep().curves)
      shown += c.points.size();
    QCOMPARE(shown, static_cast<std::size_t>(points.count()));
    QVERIFY(panel.runButton()->isEnabled());
    QVERIFY(!panel.cancelButton()->isEnabled());
  }

  void refusedRequestsAreMessages() {
    SweepPanel panel([](QString*) { return std::optional(coarseStudy()); },
                     [] { return coarseStudy().baseline(); });
    panel.setRange(study::SweepParameter::AdvanceRatio, 0.3, 0.1, 0.1);
    QVERIFY(!panel.start());
    QVERIFY2(panel.message().startsWith(QStringLiteral("Range refused: ")),
             qPrintable(panel.message()));
    panel.setRange(study::SweepParameter::CtOverSigma, 0.05, 0.07, 0.01);
    for (auto k : {SweepPanel::kBaseline, SweepPanel::kRunBest, SweepPanel::kHandDesign})
      panel.designBox(k)->setChecked(false);
    QVERIFY(!panel.start());
    QCOMPARE(panel.message(), QStringLiteral("Choose at least one design to sweep."));
    SweepPanel refused(
        [](QString* error) {
          *error = QStringLiteral("EIy: the lower bound exceeds the upper bound");
          return std::optional<study::StudySpec>();
        },
        [] { return model::DesignVector{}; });
    QVERIFY(!refused.start());
    QVERIFY(refused.message().startsWith(QStringLiteral("Settings refused: EIy")));
    QVERIFY(!refused.runner()->isBusy());
  }

  // One curve per design and shown load, forces on the left axis, moments on the right; a failed
  // point is a gap (NaN, drawn apart) in its curves and listed in the footer; the CSV has units.
  void thePlotDrawsGapsAndListsFailures() {
    SweepPlot plot;
    QVERIFY(plot.isEmptyShown());
    QVERIFY(plot.emptyText().contains(QStringLiteral("No sweep yet")));
    plot.setSweep(builtSweep());
    QVERIFY(!plot.isEmptyShown());
    QCOMPARE(plot.curveCount(), std::size_t{12});
    const QwtPlotCurve* fz = plot.curve(0, loads::kFz);
    QVERIFY(fz != nullptr);
    QCOMPARE(fz->dataSize(), std::size_t{3});
    QVERIFY(std::isnan(fz->sample(1).y()));
    QCOMPARE(fz->sample(2).y(), 0.06);
    QCOMPARE(fz->boundingRect().bottom(), 0.06);  // the gap has no say in the scale
    QCOMPARE(plot.curve(1, loads::kMz)->yAxis(), QwtAxisId(QwtAxis::YRight));
    QCOMPARE(plot.curve(1, loads::kFx)->yAxis(), QwtAxisId(QwtAxis::YLeft));
    QCOMPARE(plot.curve(1, loads::kFx)->title().text(), QStringLiteral("Fx, hand design"));
    QCOMPARE(plot.failedPoints(), QStringList{QStringLiteral("baseline at \u03bc 0.2")});
    QVERIFY2(plot.footer().text().contains(QStringLiteral("baseline at \u03bc 0.2")),
             qPrintable(plot.footer().text()));
    QVERIFY(plot.axisTitle(QwtAxis::XBottom).text().contains(QStringLiteral("advance ratio")));
    QVERIFY(plot.axisTitle(QwtAxis::YLeft).text().contains(QStringLiteral("F / T")));
    QVERIFY(plot.axisTitle(QwtAxis::YRight).text().contains(QStringLiteral("M / Q")));
    plot.setShownLoads({false, false, true, false, false, false});
    QCOMPARE(plot.curveCount(), std::size_t{2});
    QVERIFY(plot.curve(0, loads::kMx) == nullptr);
    QVERIFY(plot.isAxisVisible(QwtAxis::YLeft));
    QVERIFY(!plot.isAxisVisible(QwtAxis::YRight));  // no moment shown

    const QStringList lines = plot.csv().split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), 7);
    QVERIFY2(lines[0].startsWith(QStringLiteral(
                 "design,advance_ratio,converged,warm_started,Fx_4rev (m0 Omega^2 R^2),")),
             qPrintable(lines[0]));
    QVERIFY(lines[0].contains(QStringLiteral("Mz_4rev (m0 Omega^2 R^3)")));
    QVERIFY(lines[0].contains(QStringLiteral("Fx_4rev (/T)")));
    QVERIFY(lines[0].endsWith(QStringLiteral("Mz_4rev (/Q),wall_ms,failure")));
    QCOMPARE(lines[2], QStringLiteral("\"baseline\",0.2,false,false,,,,,,,,,,,,,100,"
                                      "\"the trim did not converge\""));
    QVERIFY2(lines[3].startsWith(QStringLiteral("\"baseline\",0.3,true,false,0.002,")),
             qPrintable(lines[3]));

    SweepPanel panel([](QString*) { return std::optional(coarseStudy()); },
                     [] { return model::DesignVector{}; });
    panel.showSweep(builtSweep(), QStringLiteral("Sweep 1 of test.rotorstudy"));
    QCOMPARE(panel.message(), QStringLiteral("Sweep 1 of test.rotorstudy"));
    QVERIFY2(panel.failedText().contains(QStringLiteral("the trim did not converge")),
             qPrintable(panel.failedText()));
    panel.loadBox(loads::kFx)->setChecked(false);
    QCOMPARE(panel.plot()->curveCount(), std::size_t{10});
    panel.clearSweep();
    QVERIFY(panel.plot()->isEmptyShown());
    QVERIFY(panel.failedText().isEmpty());
  }
};

QTEST_MAIN(TestSweepPanel)
#include "test_sweep_panel.moc"
