// Save As of a window with no session file: the runs kept in memory go into the new session, so
// the file holds what the window showed (the run's generations, evaluations and responses), the
// plots stay, and closing no longer asks about a run in memory. A saved run that was stopped
// resumes from the file like any session's run: its evaluations are there.
#include <QAction>
#include <QFile>
#include <QMenu>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include <optional>
#include <string>

#include "answer_question.hpp"
#include "rotorstudio/database/session.hpp"
#include "rotorstudio/ui/azimuth_plot.hpp"
#include "rotorstudio/ui/convergence_plot.hpp"
#include "rotorstudio/ui/main_window.hpp"
#include "rotorstudio/ui/recent_files.hpp"
#include "rotorstudio/ui/reduction_plot.hpp"
#include "rotorstudio/ui/run_controller.hpp"
#include "rotorstudio/ui/runs_list.hpp"
#include "rotorstudio/ui/settings_panel.hpp"
#include "short_study.hpp"

using namespace rotorstudio::ui;
using rotorstudio::database::Session;
using testing::answerNextQuestion;
using testing::shortStudy;

namespace {

constexpr int kRunTimeoutMs = 60'000;

// Shows `window` and runs the short study with `generations` in it, with no session file, stopping
// it after its first generation if `stop_at_once`; its summary, or none when it did not end in
// time.
std::optional<RunSummary> runInMemory(MainWindow& window, int generations, bool stop_at_once) {
  window.show();
  window.settingsPanel()->setStudy(shortStudy(4, generations));
  QSignalSpy finished(window.runController(), &RunController::finished);
  QMetaObject::Connection stop;
  if (stop_at_once) {
    stop = QObject::connect(window.runController(), &RunController::generationCompleted, &window,
                            [&window] { window.stopRun(); });
  }
  const bool ended = window.startRun() && finished.wait(kRunTimeoutMs);
  QObject::disconnect(stop);
  if (!ended)
    return std::nullopt;
  return finished.at(0).at(0).value<RunSummary>();
}

}  // namespace

class TestSaveRunInMemory : public QObject {
  Q_OBJECT

 private slots:
  void init() { rotorstudio::ui::RecentFiles().clear(); }

  void saveAsWritesTheRunKeptInMemory() {
    MainWindow window;
    const std::optional<RunSummary> ran = runInMemory(window, 2, false);
    QVERIFY(ran.has_value());
    const RunSummary& summary = *ran;
    QCOMPARE(summary.status, QStringLiteral("completed"));
    QCOMPARE(summary.run_id, 0);  // in memory
    const auto history = window.convergencePlot()->points();
    QCOMPARE(history.size(), std::size_t{3});  // generations 0 to 2
    const auto baseline = window.tipResponsePlot()->baseline();
    const auto best = window.tipResponsePlot()->best();
    QVERIFY(!baseline.empty() && !best.empty());
    QVERIFY(window.reductionPlot()->reductions().has_value());
    const auto reductions = *window.reductionPlot()->reductions();

    const QString path = dir_.filePath(QStringLiteral("mem.rotorstudy"));
    QVERIFY2(window.saveSessionAs(path), qPrintable(window.message()));
    QVERIFY2(window.message().contains(QStringLiteral("1 run(s) kept in memory")),
             qPrintable(window.message()));
    QCOMPARE(window.sessionPath(), path);

    // The plots stay: the same run, now read from the file.
    const auto shown = window.convergencePlot()->points();
    QCOMPARE(shown.size(), history.size());
    for (std::size_t g = 0; g < shown.size(); ++g) {
      QCOMPARE(shown[g].generation, history[g].generation);
      QCOMPARE(shown[g].best, history[g].best);
      QCOMPARE(shown[g].mean, history[g].mean);
    }
    QCOMPARE(window.tipResponsePlot()->baseline().flap, baseline.flap);
    QCOMPARE(window.tipResponsePlot()->best().flap, best.flap);
    QVERIFY(window.reductionPlot()->reductions().has_value());
    for (std::size_t k = 0; k < reductions.size(); ++k)
      QCOMPARE((*window.reductionPlot()->reductions())[k], reductions[k]);
    QCOMPARE(window.runsList()->count(), 1);
    QVERIFY2(window.runsList()->item(0)->text().contains(QStringLiteral("completed, gen. 2/2")),
             qPrintable(window.runsList()->item(0)->text()));

    // The file holds the run: its row, generations, responses and evaluations.
    Session session = Session::open(path.toStdString(), true);
    const auto runs = session.runs();
    QCOMPARE(runs.size(), std::size_t{1});
    QCOMPARE(runs[0].status, std::string("completed"));
    QCOMPARE(runs[0].last_generation, 2);
    QCOMPARE(runs[0].best_objective, summary.best_objective);
    QCOMPARE(session.generations(runs[0].id).size(), history.size());
    bool has_baseline = false, has_best = false;
    for (const auto& r : session.responses(runs[0].id)) {
      has_baseline = has_baseline || r.label == "baseline";
      has_best = has_best || r.label.rfind("best of generation", 0) == 0;
    }
    QVERIFY(has_baseline && has_best);
    rotorstudio::study::EvaluationCache cache;
    QVERIFY(session.loadCache(cache) > 0);

    // Nothing is in memory only any more: closing asks nothing.
    bool asked = false;
    answerNextQuestion(QMessageBox::Cancel, &asked);
    QVERIFY(window.close());
    QVERIFY(!asked);
  }

  void aSavedStoppedRunResumesFromTheFile() {
    MainWindow window;
    const std::optional<RunSummary> ran = runInMemory(window, 2, true);
    QVERIFY(ran.has_value());
    QCOMPARE(ran->status, QStringLiteral("stopped"));

    const QString path = dir_.filePath(QStringLiteral("stopped.rotorstudy"));
    QVERIFY2(window.saveSessionAs(path), qPrintable(window.message()));
    QCOMPARE(window.runsList()->count(), 1);
    QVERIFY2(window.runsList()->item(0)->text().contains(QStringLiteral("stopped")),
             qPrintable(window.runsList()->item(0)->text()));
    const long long run = window.runsList()->selectedRun();
    QVERIFY(run != 0);
    const long long computed_before = Session::open(path.toStdString(), true).run(run).computed;
    QVERIFY(computed_before > 0);
    QSignalSpy finished(window.runController(), &RunController::finished);
    QVERIFY2(window.resumeRun(run), qPrintable(window.message()));
    QVERIFY(finished.wait(kRunTimeoutMs));
    QCOMPARE(finished.at(0).at(0).value<RunSummary>().status, QStringLiteral("completed"));
    QVERIFY2(window.runsList()->item(0)->text().contains(QStringLiteral("completed, gen. 2/2")),
             qPrintable(window.runsList()->item(0)->text()));
  }

  void aNewSessionAfterARunInMemoryHoldsIt() {
    MainWindow window;
    QVERIFY(runInMemory(window, 1, false).has_value());
    const QString path = dir_.filePath(QStringLiteral("new.rotorstudy"));
    QVERIFY2(window.newSession(path), qPrintable(window.message()));
    QVERIFY(QFile::exists(path));
    QCOMPARE(window.sessionPath(), path);
    QCOMPARE(window.runsList()->count(), 1);
    QVERIFY(!window.convergencePlot()->points().empty());
  }

  void openingARecentSessionOverARunInMemoryAsksFirst() {
    const QString other = dir_.filePath(QStringLiteral("other.rotorstudy"));
    Session::create(other.toStdString(), shortStudy(4, 1));
    MainWindow window;
    QVERIFY(runInMemory(window, 1, false).has_value());
    window.recentFiles()->add(other);
    QAction* open = nullptr;
    for (QAction* action : window.recentMenu()->actions()) {
      if (action->data().toString() == other)
        open = action;
    }
    QVERIFY(open != nullptr);
    bool asked = false;
    answerNextQuestion(QMessageBox::Cancel, &asked);
    open->trigger();
    QVERIFY(asked);
    QVERIFY(window.sessionPath().isEmpty());  // the run in memory stays
    QVERIFY(!window.convergencePlot()->points().empty());
    asked = false;
    answerNextQuestion(QMessageBox::Discard, &asked);
    open->trigger();
    QVERIFY(asked);
    QCOMPARE(window.sessionPath(), other);
  }

  void aFileThatExistsIsNotWrittenOverAndTheRunStaysInMemory() {
    MainWindow window;
    QVERIFY(runInMemory(window, 1, false).has_value());
    const QString path = dir_.filePath(QStringLiteral("taken.rotorstudy"));
    {
      QFile taken(path);
      QVERIFY(taken.open(QIODevice::WriteOnly));
      taken.write("someone else's file\n");
    }
    QVERIFY(!window.saveSessionAs(path));
    QFile taken(path);
    QVERIFY(taken.open(QIODevice::ReadOnly));
    QCOMPARE(taken.readAll(), QByteArray("someone else's file\n"));
    QVERIFY(window.sessionPath().isEmpty());
    QVERIFY(!window.convergencePlot()->points().empty());
    bool asked = false;
    answerNextQuestion(QMessageBox::Discard, &asked);
    QVERIFY(window.close());
    QVERIFY(asked);  // still in memory only
  }

 private:
  QTemporaryDir dir_;  // each test's files have names of their own
};

QTEST_MAIN(TestSaveRunInMemory)
#include "test_save_run_in_memory.moc"
