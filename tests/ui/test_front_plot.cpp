// The Pareto front plot (front_plot.hpp): the latest front over the earlier generations' fronts,
// a replayed generation replacing the one shown, axes named with their normalisation, CSV and
// image exports, a click on a point of the latest front opening its design in the main window's
// Explore tab, and a short pareto run in the window (population 8, 1 generation) drawing its
// fronts live and from the session.
#include <qwt_plot_curve.h>
#include <qwt_text.h>

#include <QFileInfo>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QtTest>

#include "rotorstudio/database/session.hpp"
#include "rotorstudio/ui/explore_panel.hpp"
#include "rotorstudio/ui/front_plot.hpp"
#include "rotorstudio/ui/main_window.hpp"
#include "rotorstudio/ui/run_controller.hpp"
#include "rotorstudio/ui/settings_panel.hpp"
#include "short_study.hpp"

using namespace rotorstudio;
using namespace rotorstudio::ui;

namespace {

study::ObjectiveSpec fzAgainstMass() {
  study::ObjectiveSpec o;
  o.kind = study::ObjectiveKind::Pareto;
  o.pareto = {2, 8};  // Fz, mass
  return o;
}

GenerationFront front(int generation, double shift) {
  GenerationFront f{generation, {}};
  for (int i = 0; i < 3; ++i) {
    const double t = 0.1 * i;
    f.points.push_back({{0.01 + t * 1e-3, 0.027, 0.006, 0.9 + t}, {0.6 + t + shift, 1.1 - t}});
  }
  return f;
}

// The canvas position of the latest front's point i.
QPoint canvasPosition(const FrontPlot& plot, std::size_t i) {
  const QPointF f = plot.latestCurve()->sample(static_cast<int>(i));
  return {static_cast<int>(std::lround(plot.transform(QwtAxis::XBottom, f.x()))),
          static_cast<int>(std::lround(plot.transform(QwtAxis::YLeft, f.y())))};
}

}  // namespace

class TestFrontPlot : public QObject {
  Q_OBJECT

 private slots:
  void showsTheLatestFrontOverTheEarlierOnes() {
    FrontPlot plot;
    QVERIFY(plot.isEmptyShown());
    plot.setObjectives(fzAgainstMass());
    QCOMPARE(plot.axisTitle(QwtAxis::XBottom).text(), QStringLiteral("Fz 4/rev / baseline"));
    QCOMPARE(plot.axisTitle(QwtAxis::YLeft).text(), QStringLiteral("mass / baseline"));
    plot.append(front(0, 0.2));
    plot.append(front(1, 0.1));
    QVERIFY(!plot.isEmptyShown());
    QCOMPARE(plot.latestCurve()->dataSize(), std::size_t{3});
    QCOMPARE(plot.earlierCurve()->dataSize(), std::size_t{3});
    QCOMPARE(plot.latestCurve()->sample(0).x(), 0.7);
    plot.append(front(1, 0.0));  // generation 1 replayed
    QCOMPARE(plot.fronts().size(), std::size_t{2});
    QCOMPARE(plot.latestCurve()->sample(0).x(), 0.6);
    plot.append(front(2, -0.1));
    QCOMPARE(plot.earlierCurve()->dataSize(), std::size_t{6});
    const QStringList lines = plot.csv().split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), 10);
    QCOMPARE(
        lines[0],
        QStringLiteral("generation,latest,Fz_over_baseline,mass_over_baseline,EIy,EIz,GJ,mass"));
    QVERIFY2(lines[9].startsWith(QStringLiteral("2,1,")), qPrintable(lines[9]));
    QVERIFY2(lines[1].startsWith(QStringLiteral("0,0,0.8,")), qPrintable(lines[1]));
    QTemporaryDir dir;
    QCOMPARE(plot.exportImage(dir.filePath(QStringLiteral("front.png"))), QString());
    QVERIFY(QFileInfo(dir.filePath(QStringLiteral("front.png"))).size() > 500);
    plot.setHistory({front(0, 0.0)});
    QCOMPARE(plot.earlierCurve()->dataSize(), std::size_t{0});
    plot.clear();
    QVERIFY(plot.isEmptyShown());
  }

  void aClickOnTheLatestFrontChoosesItsDesign() {
    FrontPlot plot;
    plot.resize(600, 400);
    plot.setObjectives(fzAgainstMass());
    plot.append(front(0, 0.3));
    plot.append(front(1, 0.0));
    plot.show();
    QVERIFY(QTest::qWaitForWindowExposed(&plot));
    plot.replot();
    QSignalSpy chosen(&plot, &FrontPlot::designChosen);
    QTest::mouseClick(plot.canvas(), Qt::LeftButton, {}, canvasPosition(plot, 2));
    QCOMPARE(chosen.count(), 1);
    const auto x = chosen.at(0).at(0).value<model::DesignVector>();
    QCOMPARE(x, plot.fronts().back().points[2].design);
    QCOMPARE(plot.pointAt(QPoint(-100, -100)), std::optional<std::size_t>());
  }

  void theWindowOpensAChosenDesignInExplore() {
    MainWindow window;
    FrontPlot* plot = window.frontPlot();
    QVERIFY(plot != nullptr);
    QVERIFY(plot->isHidden());  // no pareto study shown
    const model::DesignVector x{0.0101, 0.0272, 0.0061, 0.95};
    emit plot->designChosen(x);
    QCOMPARE(window.explorePanel()->handDesign(), x);
    auto* tabs = window.findChild<QTabWidget*>(QStringLiteral("mainTabs"));
    QVERIFY(tabs != nullptr);
    QCOMPARE(tabs->currentWidget(), static_cast<QWidget*>(window.explorePanel()));
  }

  void aParetoRunDrawsItsFrontsLiveAndFromTheSession() {
    QStandardPaths::setTestModeEnabled(true);
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("pareto.rotorstudy"));
    study::StudySpec spec = testing::shortStudy(8, 1);
    spec.objective = fzAgainstMass();
    spec.objective.pareto = {2, 4};  // Fz, My
    spec.optimizer = optim::OptimizerKind::Nsga2;
    MainWindow window;
    window.show();
    window.settingsPanel()->setStudy(spec);
    QVERIFY(window.newSession(path));
    QSignalSpy generations(window.runController(), &RunController::generationCompleted);
    QSignalSpy finished(window.runController(), &RunController::finished);
    QVERIFY(window.startRun());
    QVERIFY(!window.frontPlot()->isHidden());
    QCOMPARE(window.frontPlot()->axisTitle(QwtAxis::YLeft).text(),
             QStringLiteral("My 4/rev / baseline"));
    QVERIFY(generations.wait(60'000));
    // Live: one front per generation the window has handled.
    QCOMPARE(window.frontPlot()->fronts().size(), static_cast<std::size_t>(generations.count()));
    QVERIFY(finished.wait(60'000));
    auto session = database::Session::open(path.toStdString(), true);
    const std::vector<study::FrontPoint> stored = session.front(1, 1);
    QVERIFY(!stored.empty());
    QCOMPARE(window.frontPlot()->fronts().size(), std::size_t{2});
    QCOMPARE(window.frontPlot()->fronts().back().points, stored);
    QCOMPARE(window.frontPlot()->latestCurve()->dataSize(), stored.size());

    MainWindow reader;  // a stored run's fronts, from the session
    QVERIFY(reader.openSession(path));
    QVERIFY(!reader.frontPlot()->isHidden());
    QCOMPARE(reader.frontPlot()->fronts().size(), std::size_t{2});
    QCOMPARE(reader.frontPlot()->fronts().front().points, session.front(1, 0));
  }
};

QTEST_MAIN(TestFrontPlot)
#include "test_front_plot.moc"
