// The Explore tab: the comparison table passes QAbstractItemModelTester and shows loads, changes
// against the baseline and untrimmed designs; a hand design is evaluated in the background (the
// call returns at once) beside the baseline and a run's best; cross-evaluation uses the run's own
// study with the chosen inflow; refused settings, an engine error and a cancel are messages,
// never a crash.
#include <qwt_column_symbol.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_multi_barchart.h>
#include <qwt_text.h>

#include <QAbstractItemModelTester>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QPushButton>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QtTest>

#include "rotorstudio/aeroelastic/rotor_evaluation.hpp"
#include "rotorstudio/study/design_sensitivity.hpp"
#include "rotorstudio/ui/airloads_plots.hpp"
#include "rotorstudio/ui/comparison_plot.hpp"
#include "rotorstudio/ui/comparison_table_model.hpp"
#include "rotorstudio/ui/design_evaluator.hpp"
#include "rotorstudio/ui/explore_panel.hpp"
#include "rotorstudio/ui/sensitivity_panel.hpp"
#include "rotorstudio/ui/sensitivity_table_model.hpp"
#include "select_key.hpp"
#include "short_study.hpp"

using namespace rotorstudio::ui;
using rotorstudio::ui::testing::selectKey;
using rotorstudio::ui::testing::shortStudy;

namespace {

constexpr int kEvaluationTimeoutMs = 60'000;

ExplorePanel::StudySource shortStudySource() {
  return [](QString*) { return std::optional(shortStudy(4, 1)); };
}

ComparisonColumn column(const QString& label, double scale, bool converged) {
  ComparisonColumn c;
  c.label = label;
  c.result.converged = converged;
  c.result.failure = converged ? "" : "the trim did not converge";
  c.result.trim_iterations = 5;
  c.result.normalized = {0.1 * scale, 0.2, 0.3, 0.4, 0.5, 0.6};
  c.reduction_percent = {100.0 * (1.0 - scale), 0, 0, 0, 0, 0};
  c.objective = scale;
  return c;
}

}  // namespace

class TestExplorePanel : public QObject {
  Q_OBJECT

 private slots:
  void theComparisonTable() {
    ComparisonTableModel model;
    QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
    QCOMPARE(model.rowCount(), 0);
    Comparison c;
    c.columns = {column(QStringLiteral("baseline"), 1.0, true),
                 column(QStringLiteral("hand design"), 0.8, true),
                 column(QStringLiteral("odd"), 2.0, false)};
    model.setComparison(c);
    QCOMPARE(model.rowCount(), 8);
    QCOMPARE(model.columnCount(), 3);
    QCOMPARE(model.headerData(1, Qt::Horizontal).toString(), QStringLiteral("hand design"));
    QCOMPARE(model.headerData(0, Qt::Vertical).toString(), QStringLiteral("4/rev Fx"));
    QCOMPARE(model.index(0, 0).data().toString(), QStringLiteral("0.1"));
    QCOMPARE(model.index(0, 1).data().toString(), QStringLiteral("0.08 (-20.0 %)"));
    QCOMPARE(model.index(ComparisonTableModel::kObjectiveRow, 1).data().toString(),
             QStringLiteral("0.8000"));
    QCOMPARE(model.index(0, 2).data().toString(), QStringLiteral("-"));
    QCOMPARE(model.index(ComparisonTableModel::kTrimRow, 2).data().toString(),
             QStringLiteral("no"));
    QVERIFY(model.index(0, 2).data(Qt::ToolTipRole).toString().contains(QStringLiteral("trim")));
    model.setComparison({});
    QCOMPARE(model.columnCount(), 0);
  }

  // The study's constraints: a row each, headed with its unit; value and margin per design, what
  // decides it as the tooltip, a violated one in red, "-" where the design has none (a trim
  // constraint of a design that did not trim).
  void theConstraintRows() {
    namespace study = rotorstudio::study;
    Comparison c;
    c.constraints = {study::kConstraintInfo[0], study::kConstraintInfo[3]};
    c.columns = {column(QStringLiteral("baseline"), 1.0, true),
                 column(QStringLiteral("hand design"), 0.8, true),
                 column(QStringLiteral("odd"), 2.0, false)};
    const auto placement = [](double value) {
      return study::ConstraintValue{study::kFrequencyPlacement,
                                    "/rev",
                                    value,
                                    0.2,
                                    std::nullopt,
                                    value - 0.2,
                                    std::max(0.0, 0.2 - value) / 0.2,
                                    "torsion 1 at 3.900 /rev"};
    };
    c.columns[0].constraints.values = {
        placement(0.34), {study::kCollective, "deg", 8.5, 2.0, 14.0, 5.5, 0.0, "trimmed theta0"}};
    c.columns[1].constraints.values = {
        placement(0.1), {study::kCollective, "deg", 9.0, 2.0, 14.0, 5.0, 0.0, "trimmed theta0"}};
    c.columns[2].constraints.values = {placement(0.3)};
    ComparisonTableModel model;
    QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
    model.setComparison(c);
    const int first = ComparisonTableModel::kFirstConstraintRow;
    QCOMPARE(model.rowCount(), first + 2);
    QCOMPARE(model.headerData(first, Qt::Vertical).toString(),
             QStringLiteral("frequency placement (/rev)"));
    QCOMPARE(model.headerData(first + 1, Qt::Vertical).toString(),
             QStringLiteral("collective (deg)"));
    QCOMPARE(model.index(first, 0).data().toString(), QStringLiteral("0.340 (margin +0.140)"));
    QCOMPARE(model.index(first, 1).data().toString(), QStringLiteral("0.100 (margin -0.100)"));
    QVERIFY(model.index(first, 1).data(Qt::BackgroundRole).value<QColor>().isValid());
    QVERIFY(!model.index(first, 0).data(Qt::BackgroundRole).isValid());
    QCOMPARE(model.index(first, 1).data(Qt::ToolTipRole).toString(),
             QStringLiteral("torsion 1 at 3.900 /rev"));
    QCOMPARE(model.index(first + 1, 2).data().toString(), QStringLiteral("-"));
  }

  // The hand design's sensitivities, computed in the background: one row per design variable,
  // one column per 4/rev load and objective, each cell the elasticity (x / f) df/dx of the
  // engine's derivatives for the same design and model.
  void theHandDesignsSensitivities() {
    namespace study = rotorstudio::study;
    ExplorePanel panel(shortStudySource());
    auto hand = shortStudy(4, 1).baseline();
    hand.GJ *= 1.1;
    panel.setHandDesign(hand);
    SensitivityPanel* view = panel.sensitivityPanel();
    QSignalSpy finished(view, &SensitivityPanel::finished);
    view->computeButton()->click();
    QVERIFY(view->isBusy());
    QVERIFY(!view->computeButton()->isEnabled());
    QVERIFY(finished.wait(kEvaluationTimeoutMs));
    QVERIFY(view->computeButton()->isEnabled());
    SensitivityTableModel* model = view->model();
    QCOMPARE(model->rowCount(), 4);
    QCOMPARE(model->columnCount(), SensitivityTableModel::kOutputs);
    QCOMPARE(model->headerData(3, Qt::Vertical).toString(), QStringLiteral("mass"));
    QCOMPARE(model->headerData(2, Qt::Horizontal).toString(), QStringLiteral("4/rev Fz"));
    QCOMPARE(model->headerData(7, Qt::Horizontal).toString(), QStringLiteral("J min-max"));
    const auto spec = shortStudy(4, 1);
    const auto baseline = rotorstudio::aeroelastic::evaluateRotor(
        rotorstudio::model::applyDesign(spec.rotor, spec.baseline(), "test"));
    // The design as the spin boxes hold it (their decimals round it).
    const auto shown = panel.handDesign();
    const study::DesignSensitivities s =
        study::designSensitivities(spec.rotor, shown, baseline.vibratory.normalized);
    const double expected = shown.GJ / s.design.normalized[5] * s.variables[2].loads[5].h;
    QCOMPARE(model->elasticity(2, 5), expected);
    QCOMPARE(model->index(2, 5).data().toString(), QLocale::c().toString(expected, 'f', 2));
    QVERIFY(model->index(2, 5).data(Qt::ToolTipRole).toString().contains(QStringLiteral("/ dGJ")));
    QVERIFY2(view->message().contains(QStringLiteral("hand design")), qPrintable(view->message()));
  }

  // A design whose objective is above the baseline's under the model compared (J > 1 with the
  // min-max objective) is flagged in the table (colour, tooltip, header) and in the plot.
  void aDesignWorseThanTheBaselineIsFlagged() {
    Comparison c;
    c.model = QStringLiteral("Free vortex wake inflow, quasi-steady aerodynamics");
    c.columns = {column(QStringLiteral("baseline"), 1.0, true),
                 column(QStringLiteral("best of run 2"), 1.08, true),
                 column(QStringLiteral("hand design"), 0.9, true),
                 column(QStringLiteral("odd"), 2.0, false)};
    QVERIFY(!worseThanBaseline(c, 0));
    QVERIFY(worseThanBaseline(c, 1));
    QVERIFY(!worseThanBaseline(c, 2));
    QVERIFY(!worseThanBaseline(c, 3));  // not trimmed: its failure says so instead
    ComparisonTableModel model;
    model.setComparison(c);
    const QModelIndex worse = model.index(ComparisonTableModel::kObjectiveRow, 1);
    QVERIFY(worse.data(Qt::BackgroundRole).value<QColor>().isValid());
    const QString tip = worse.data(Qt::ToolTipRole).toString();
    QVERIFY2(tip.contains(QStringLiteral("J 1.0800 above the baseline's 1.0000")), qPrintable(tip));
    QVERIFY(tip.contains(c.model));
    QVERIFY(model.headerData(1, Qt::Horizontal).toString().contains(QStringLiteral("\u26a0")));
    QVERIFY(
        !model.index(ComparisonTableModel::kObjectiveRow, 2).data(Qt::BackgroundRole).isValid());
    QCOMPARE(model.headerData(2, Qt::Horizontal).toString(), QStringLiteral("hand design"));
    ComparisonPlot plot;
    plot.setComparison(c);
    const QList<QwtText> titles = plot.chart()->barTitles();
    QVERIFY(titles[1].text().contains(QStringLiteral("worse than the baseline")));
    QCOMPARE(titles[2].text(), QStringLiteral("hand design"));
    QCOMPARE(plot.chart()->symbol(1)->palette().brush(QPalette::Window).style(), Qt::BDiagPattern);
    QCOMPARE(plot.chart()->symbol(2)->palette().brush(QPalette::Window).style(), Qt::SolidPattern);
    QVERIFY2(plot.footer().text().contains(QStringLiteral("best of run 2: J 1.0800")),
             qPrintable(plot.footer().text()));
    // The load names have an axis title below them (without one Qwt clipped their descenders,
    // "Fv" for Fy), and the amplitudes their normalisation.
    QCOMPARE(plot.axisTitle(QwtAxis::XBottom).text(),
             QStringLiteral("4/rev hub load (fixed frame)"));
    QVERIFY(plot.axisTitle(QwtAxis::YLeft).text().contains(QStringLiteral("F / T, M / Q")));
  }

  void aHandDesignIsEvaluatedInTheBackground() {
    ExplorePanel panel(shortStudySource());
    const auto baseline = shortStudy(4, 1).baseline();
    auto hand = baseline;
    hand.EIy *= 1.2;
    panel.setHandDesign(hand);
    auto best = baseline;
    best.GJ *= 0.9;
    panel.setRunBest(3, best, shortStudy(4, 1));
    QSignalSpy finished(panel.evaluator(), &DesignEvaluator::finished);
    QVERIFY(panel.evaluate());
    QVERIFY(panel.evaluator()->isBusy());  // returned at once
    QVERIFY(!panel.evaluateButton()->isEnabled());
    QVERIFY(panel.cancelButton()->isEnabled());
    QVERIFY(!panel.evaluate());  // one at a time
    QVERIFY(finished.wait(kEvaluationTimeoutMs));
    ComparisonTableModel* model = panel.model();
    QCOMPARE(model->columnCount(), 3);
    QCOMPARE(model->headerData(0, Qt::Horizontal).toString(), QStringLiteral("baseline"));
    // GJ 10 % below the baseline's raises a 4/rev load: J above 1, flagged.
    QCOMPARE(model->headerData(1, Qt::Horizontal).toString(),
             QStringLiteral("\u26a0 best of run 3"));
    QVERIFY(model->comparison().columns[1].objective > 1.0);
    QCOMPARE(model->headerData(2, Qt::Horizontal).toString(), QStringLiteral("hand design"));
    const auto& columns = model->comparison().columns;
    QVERIFY(columns[2].result.converged);
    QCOMPARE(columns[2].result.design.EIy, hand.EIy);
    QCOMPARE(columns[0].reduction_percent[0], 0.0);
    QVERIFY(columns[2].reduction_percent[0] != 0.0);
    QVERIFY2(panel.message().contains(QStringLiteral("Linear (Drees) inflow")),
             qPrintable(panel.message()));
    QVERIFY(panel.evaluateButton()->isEnabled());
    QCOMPARE(panel.plot()->chart()->dataSize(), std::size_t{6});  // one group of bars per load
    const QStringList csv = panel.plot()->csv().split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    QCOMPARE(csv.size(), 4);
    QVERIFY(csv[3].startsWith(QStringLiteral("\"hand design\",true,")));
    QTemporaryDir dir;
    const QString image = dir.filePath(QStringLiteral("comparison.png"));
    QCOMPARE(panel.plot()->exportImage(image), QString());
    // The hand design's airloads: spanwise at the chosen azimuth, and over the disk.
    SpanwiseAirloadsPlot* spanwise = panel.spanwisePlot();
    const std::size_t stations = spanwise->liftCurve()->dataSize();
    QVERIFY(stations > 10);
    QCOMPARE(spanwise->inflowCurve()->dataSize(), stations);
    QCOMPARE(spanwise->azimuthDeg(), 90.0);
    QVERIFY(spanwise->title().text().contains(QStringLiteral("hand design")));
    QVERIFY(spanwise->axisTitle(QwtAxis::YRight).text().contains(QStringLiteral("\u03a9R")));
    panel.airloadsAzimuth()->setValue(182.0);  // the nearest computed azimuth
    QCOMPARE(spanwise->azimuthDeg(), 180.0);
    const QStringList rows = spanwise->csv().split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    QCOMPARE(rows.front(), QStringLiteral("psi_deg,r_over_R,M2_cl,lambda"));
    QCOMPARE(static_cast<std::size_t>(rows.size()), stations + 1);
    QVERIFY(rows[1].startsWith(QStringLiteral("180,")));
    // Lift on the advancing blade's outer part; the inflow map finite on the blades' annulus and
    // empty inside the first station and outside the tip.
    QVERIFY(spanwise->liftCurve()->sample(static_cast<int>(stations) - 3).y() > 0.0);
    InflowDiskMap* disk = panel.diskMap();
    QVERIFY(disk->hasData());
    QVERIFY(std::isfinite(disk->valueAt(0.7, 0.0)));
    QVERIFY(std::isfinite(disk->valueAt(0.0, -0.7)));
    QVERIFY(std::isnan(disk->valueAt(0.05, 0.0)));
    QVERIFY(std::isnan(disk->valueAt(1.1, 0.0)));
    QCOMPARE(disk->csv().split(QLatin1Char('\n'), Qt::SkipEmptyParts).size(),
             static_cast<qsizetype>(72 * stations + 1));
    QCOMPARE(disk->exportImage(dir.filePath(QStringLiteral("disk.png"))), QString());
  }

  void crossEvaluationUsesTheChosenInflow() {
    ExplorePanel panel(shortStudySource());
    QVERIFY(!panel.crossEvaluateButton()->isEnabled());  // no run yet
    QVERIFY(!panel.crossEvaluate());
    panel.setRunBest(1, shortStudy(4, 1).baseline(), shortStudy(4, 1));
    QVERIFY(selectKey(panel.inflowBox(), "uniform"));
    QSignalSpy finished(panel.evaluator(), &DesignEvaluator::finished);
    QVERIFY(panel.crossEvaluateButton()->isEnabled());
    panel.crossEvaluateButton()->click();
    QVERIFY(finished.wait(kEvaluationTimeoutMs));
    const Comparison& c = panel.model()->comparison();
    QVERIFY2(c.model.startsWith(QStringLiteral("Uniform momentum inflow")), qPrintable(c.model));
    QCOMPARE(c.columns.size(), std::size_t{2});
    QCOMPARE(c.columns[1].reduction_percent[2], 0.0);  // the baseline design, same model
  }

  void problemsAreMessages() {
    ExplorePanel refusing([](QString* error) {
      if (error)  // may be null
        *error = QStringLiteral("GJ: the lower bound exceeds the upper bound");
      return std::optional<rotorstudio::study::StudySpec>();
    });
    QVERIFY(!refusing.evaluate());
    QVERIFY(refusing.message().contains(QStringLiteral("Settings refused: GJ")));

    ExplorePanel panel(shortStudySource());
    auto bad = shortStudy(4, 1);
    bad.ga.population = 1;  // the engine refuses the study
    panel.setRunBest(2, bad.baseline(), bad);
    QSignalSpy failed(panel.evaluator(), &DesignEvaluator::failed);
    QVERIFY(panel.crossEvaluate());
    QVERIFY(failed.wait(kEvaluationTimeoutMs));
    QVERIFY2(panel.message().startsWith(QStringLiteral("The evaluation failed")),
             qPrintable(panel.message()));
    QVERIFY(panel.evaluateButton()->isEnabled());
  }

  void aCancelSkipsTheRest() {
    ExplorePanel panel(shortStudySource());
    QSignalSpy cancelled(panel.evaluator(), &DesignEvaluator::cancelled);
    QVERIFY(panel.evaluate());
    panel.cancelButton()->click();
    QVERIFY(cancelled.wait(kEvaluationTimeoutMs));
    QCOMPARE(panel.message(), QStringLiteral("Cancelled."));
    QCOMPARE(panel.model()->columnCount(), 0);
  }
};

QTEST_MAIN(TestExplorePanel)
#include "test_explore_panel.moc"
