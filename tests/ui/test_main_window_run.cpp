// The main window driving real short runs: the plots fill, the session file is written and its
// runs listed, Stop is enabled only while running, closing the window stops a run, a corrupt
// session file and a refused bound give visible messages.
#include <qwt_plot_barchart.h>
#include <qwt_plot_curve.h>

#include <QAction>
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFile>
#include <QLabel>
#include <QMessageBox>
#include <QPointer>
#include <QPushButton>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QThread>
#include <QtTest>

#include "answer_question.hpp"
#include "rotorstudio/database/session.hpp"
#include "rotorstudio/study/study_service.hpp"
#include "rotorstudio/ui/azimuth_plot.hpp"
#include "rotorstudio/ui/convergence_plot.hpp"
#include "rotorstudio/ui/main_window.hpp"
#include "rotorstudio/ui/plot_refresher.hpp"
#include "rotorstudio/ui/reduction_plot.hpp"
#include "rotorstudio/ui/rotor_document.hpp"
#include "rotorstudio/ui/rotor_form.hpp"
#include "rotorstudio/ui/rotor_panel.hpp"
#include "rotorstudio/ui/run_controller.hpp"
#include "rotorstudio/ui/runs_list.hpp"
#include "rotorstudio/ui/settings_panel.hpp"
#include "rotorstudio/ui/variable_editor.hpp"
#include "short_study.hpp"
#include "write_file.hpp"

using rotorstudio::ui::MainWindow;
using rotorstudio::ui::RunController;
using rotorstudio::ui::testing::answerNextQuestion;
using rotorstudio::ui::testing::shortStudy;

namespace {

constexpr int kRunTimeoutMs = 60'000;

// Whether a label of the status bar shows `text` exactly.
bool statusShows(MainWindow& window, const QString& text) {
  for (const QLabel* label : window.statusBar()->findChildren<QLabel*>()) {
    if (label->text() == text)
      return true;
  }
  return false;
}

// The error box the window opened (not waited for), closed once found; its text.
QString takeErrorBox(MainWindow& window) {
  auto* box = window.findChild<QMessageBox*>(QStringLiteral("errorBox"));
  if (box == nullptr || !box->isVisible())
    return {};
  const QString text = box->text();
  box->close();
  return text;
}

}  // namespace

class TestMainWindowRun : public QObject {
  Q_OBJECT

 private slots:
  // The sessions these tests open must not reach the user's recent-files list.
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void aRunFillsThePlotsAndTheSession() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("window.rotorstudy"));
    MainWindow window;
    window.show();
    window.settingsPanel()->setStudy(shortStudy(4, 1));
    QVERIFY(window.newSession(path));
    QVERIFY(!window.stopButton()->isEnabled());
    // An undoable rotor edit; undo is off while the run goes (the rotor editor is locked).
    const double lock = window.rotorDocument()->rotor().lock_number;
    QCOMPARE(window.rotorDocument()->setValue(
                 rotorstudio::ui::RotorValueKey::parameter(
                     rotorstudio::ui::RotorForm::indexOf(QStringLiteral("lock_number"))),
                 lock + 0.01),
             QString());
    QAction* undo = nullptr;
    for (QAction* a : window.findChildren<QAction*>()) {
      if (a->shortcut() == QKeySequence(QKeySequence::Undo))
        undo = a;
    }
    QVERIFY(undo != nullptr && undo->isEnabled());
    QSignalSpy finished(window.runController(), &RunController::finished);
    QVERIFY(window.startRun());
    QVERIFY(window.stopButton()->isEnabled());
    QVERIFY(!window.runButton()->isEnabled());
    QVERIFY(!undo->isEnabled());
    QVERIFY(finished.wait(kRunTimeoutMs));
    QVERIFY(!window.stopButton()->isEnabled());
    QVERIFY(window.runButton()->isEnabled());
    QVERIFY(undo->isEnabled());

    QCOMPARE(window.convergencePlot()->bestCurve()->dataSize(), std::size_t{2});
    QCOMPARE(window.convergencePlot()->meanCurve()->dataSize(), std::size_t{2});
    QCOMPARE(window.reductionPlot()->chart()->dataSize(), std::size_t{6});
    for (const auto* plot : {window.tipResponsePlot(), window.hubLoadPlot()}) {
      QCOMPARE(plot->channelCount(), std::size_t{3});
      for (std::size_t k = 0; k < 3; ++k) {
        QVERIFY(plot->baselineCurve(k)->dataSize() > 10);
        QCOMPARE(plot->bestCurve(k)->dataSize(), plot->baselineCurve(k)->dataSize());
      }
    }
    // Redrawn by the timer, not once per update.
    QTRY_VERIFY(!window.convergencePlot()->isDirty());
    QVERIFY(window.convergencePlot()->replotCount() >= 1);

    QCOMPARE(window.runsList()->count(), 1);
    QVERIFY(window.runsList()->item(0)->text().contains(QStringLiteral("completed")));
    auto session = rotorstudio::database::Session::open(path.toStdString(), true);
    QCOMPARE(session.runs().size(), std::size_t{1});
    QCOMPARE(session.generations(session.runs()[0].id).size(), std::size_t{2});
  }

  void openingASessionListsItsRunsAndShowsASelectedOne() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("stored.rotorstudy"));
    {
      const auto spec = shortStudy(4, 1);
      auto session = rotorstudio::database::Session::create(path.toStdString(), spec);
      rotorstudio::study::StudyService(session).start(spec);
    }
    MainWindow window;
    QVERIFY(window.openSession(path));
    QCOMPARE(window.sessionPath(), path);
    QCOMPARE(window.runsList()->count(), 1);
    QCOMPARE(window.runsList()->selectedRun(), 1LL);  // the newest run is shown
    QCOMPARE(window.convergencePlot()->points().size(), std::size_t{2});
    QCOMPARE(window.convergencePlot()->bestCurve()->dataSize(), std::size_t{2});
    QVERIFY(window.tipResponsePlot()->bestCurve(0)->dataSize() > 10);
    QVERIFY(window.hubLoadPlot()->baselineCurve(0)->dataSize() > 10);
  }

  // The runs list follows the run going, generation by generation; the time left is
  // "estimating" until a candidate has been timed, then estimated.
  void theRunsListAndTheTimeLeftFollowTheRun() {
    QTemporaryDir dir;
    MainWindow window;
    window.show();
    window.settingsPanel()->setStudy(shortStudy(2, 2));
    QVERIFY(window.newSession(dir.filePath(QStringLiteral("live.rotorstudy"))));
    QSignalSpy generations(window.runController(), &RunController::generationCompleted);
    QSignalSpy finished(window.runController(), &RunController::finished);
    QVERIFY(window.startRun());
    QVERIFY(statusShows(window, QStringLiteral("time left: estimating\u2026")));
    QVERIFY(generations.wait(kRunTimeoutMs));  // generation 0: the window has handled it
    QCOMPARE(window.runsList()->count(), 1);
    const QString live = window.runsList()->item(0)->text();
    QVERIFY2(live.contains(QStringLiteral("running, gen. 0/2")), qPrintable(live));
    QVERIFY(!statusShows(window, QStringLiteral("time left: estimating\u2026")));
    QVERIFY(generations.wait(kRunTimeoutMs));
    QVERIFY2(window.runsList()->item(0)->text().contains(QStringLiteral("gen. 1/2")),
             qPrintable(window.runsList()->item(0)->text()));
    QVERIFY(finished.wait(kRunTimeoutMs));
    QVERIFY(window.runsList()->item(0)->text().contains(QStringLiteral("completed, gen. 2/2")));
    // An exported image's title names the plot, the study, the run and the design.
    const QString title = window.hubLoadPlot()->defaultExport().title;
    QVERIFY2(title.startsWith(QStringLiteral("Fixed-frame hub loads")), qPrintable(title));
    QVERIFY2(title.contains(QStringLiteral("min-max objective, linear (Drees) inflow, "
                                           "quasi-steady aerodynamics; run 1, best design")),
             qPrintable(title));
  }

  // A run that fails (here the free wake may not iterate enough to converge) says so whatever
  // tab is in front: the message area, the status bar and a message box; the runs list says
  // failed, not running; the plots draw nothing of it.
  void aFailedRunSaysSoWhateverTheTab() {
    QTemporaryDir dir;
    MainWindow window;
    window.show();
    QVERIFY(window.showTab(QStringLiteral("explore")));
    rotorstudio::study::StudySpec failing = shortStudy(2, 1);
    failing.rotor.analysis.inflow = rotorstudio::model::InflowKind::FreeWake;
    failing.rotor.analysis.free_wake.max_iterations = 1;
    failing.rotor.analysis.free_wake.tolerance = 1e-12;
    window.settingsPanel()->setStudy(failing);
    window.rotorDocument()->load(failing.rotor);
    QVERIFY(window.newSession(dir.filePath(QStringLiteral("failing.rotorstudy"))));
    QSignalSpy finished(window.runController(), &RunController::finished);
    QVERIFY(window.startRun());
    QVERIFY(finished.wait(kRunTimeoutMs));
    QCOMPARE(finished.at(0).at(0).value<rotorstudio::ui::RunSummary>().status,
             QStringLiteral("failed"));
    QVERIFY2(window.message().startsWith(QStringLiteral("The run failed")),
             qPrintable(window.message()));
    QCOMPARE(window.statusBar()->currentMessage(), window.message());
    QCOMPARE(takeErrorBox(window), window.message());
    QCOMPARE(window.runsList()->count(), 1);
    const QString entry = window.runsList()->item(0)->text();
    QVERIFY2(entry.contains(QStringLiteral("failed")) && !entry.contains(QStringLiteral("running")),
             qPrintable(entry));
    QCOMPARE(window.convergencePlot()->bestCurve()->dataSize(), std::size_t{0});
    QVERIFY(window.convergencePlot()->isEmptyShown());
    QVERIFY(window.tipResponsePlot()->isEmptyShown());
  }

  // A rotor file refused while the Plots tab is in front: the error is not only on the Rotor tab.
  void anImportErrorShowsWhateverTheTab() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("broken.rotor.json"));
    QVERIFY(rotorstudio::ui::testing::writeFile(path, "{ \"name\": 3 }\n"));
    MainWindow window;
    window.show();
    QVERIFY(window.showTab(QStringLiteral("plots")));
    QVERIFY(!window.rotorPanel()->importRotor(path));
    QVERIFY2(window.message().startsWith(QStringLiteral("Not imported")),
             qPrintable(window.message()));
    QVERIFY(window.message().contains(path));
    QCOMPARE(window.statusBar()->currentMessage(), window.message());
    QCOMPARE(takeErrorBox(window), window.message());
  }

  void stopAndCloseEndARun() {
    MainWindow window;
    window.show();
    window.settingsPanel()->setStudy(shortStudy(8, 50));
    QSignalSpy generations(window.runController(), &RunController::generationCompleted);
    QSignalSpy finished(window.runController(), &RunController::finished);
    QVERIFY(window.startRun());
    QVERIFY(!window.startRun());  // one run at a time, said in the message area
    QVERIFY(window.message().contains(QStringLiteral("stop it first")));
    QVERIFY(generations.wait(kRunTimeoutMs));
    window.stopButton()->click();
    QVERIFY(finished.wait(20'000));
    QVERIFY(window.message().contains(QStringLiteral("stopped")));
    QVERIFY(!window.stopButton()->isEnabled());

    // Closing the window during a run stops it and waits for its thread.
    QVERIFY(window.startRun());
    QPointer<QThread> thread = window.runController()->workerThread();
    QVERIFY(generations.wait(kRunTimeoutMs));
    QElapsedTimer clock;
    clock.start();
    bool asked = false;
    answerNextQuestion(QMessageBox::Discard, &asked);  // the run is in memory only
    QVERIFY(window.close());
    QVERIFY(asked);
    QVERIFY(clock.elapsed() < 20'000);
    QVERIFY(thread.isNull() || thread->isFinished());
  }

  // A run with no session file exists only in memory: closing asks first, as for unsaved rotor
  // edits; Cancel keeps the window, Discard closes it. A run into a session
  // file closes without a question.
  void closingWithARunInMemoryOnlyAsksFirst() {
    MainWindow window;
    window.show();
    window.settingsPanel()->setStudy(shortStudy(4, 1));
    QSignalSpy finished(window.runController(), &RunController::finished);
    QVERIFY(window.startRun());
    QVERIFY(finished.wait(kRunTimeoutMs));
    bool asked = false;
    answerNextQuestion(QMessageBox::Cancel, &asked);
    QVERIFY(!window.close());
    QVERIFY(asked);
    QVERIFY(window.isVisible());
    asked = false;
    answerNextQuestion(QMessageBox::Discard, &asked);
    QVERIFY(window.close());
    QVERIFY(asked);

    QTemporaryDir dir;
    MainWindow saved;
    saved.show();
    saved.settingsPanel()->setStudy(shortStudy(4, 1));
    QVERIFY(saved.newSession(dir.filePath(QStringLiteral("s.rotorstudy"))));
    QSignalSpy saved_finished(saved.runController(), &RunController::finished);
    QVERIFY(saved.startRun());
    QVERIFY(saved_finished.wait(kRunTimeoutMs));
    asked = false;
    answerNextQuestion(QMessageBox::Cancel, &asked);
    QVERIFY(saved.close());
    QVERIFY(!asked);
  }

  void aCorruptSessionFileShowsAnError() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("corrupt.rotorstudy"));
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write("this is not a study session\n");
    file.close();
    MainWindow window;
    window.show();
    QVERIFY(!window.openSession(path));
    QVERIFY2(window.message().contains(path), qPrintable(window.message()));
    QVERIFY(window.sessionPath().isEmpty());
    QVERIFY(!window.openSession(dir.filePath(QStringLiteral("missing.rotorstudy"))));
    QVERIFY(window.message().contains(QStringLiteral("missing.rotorstudy")));
  }

  void aLowerBoundAboveTheUpperIsRefused() {
    MainWindow window;
    window.show();
    rotorstudio::ui::VariableEditor* eiy = window.settingsPanel()->variable(0);
    eiy->lowerBox()->setValue(eiy->upperBox()->value() * 1.5);
    QLabel* note = window.settingsPanel()->messageLabel();
    QVERIFY(note->isVisible());
    QVERIFY2(note->text().contains(QStringLiteral("EIy")) &&
                 note->text().contains(QStringLiteral("lower bound")),
             qPrintable(note->text()));
    QVERIFY(!window.runButton()->isEnabled());
    QVERIFY(!window.startRun());
    QVERIFY(window.message().contains(QStringLiteral("refused")));
    QVERIFY(!window.runController()->isRunning());
    eiy->lowerBox()->setValue(eiy->upperBox()->value() * 0.5);
    QVERIFY(!note->isVisible());
    QVERIFY(window.runButton()->isEnabled());
  }
};

QTEST_MAIN(TestMainWindowRun)
#include "test_main_window_run.moc"
