// Sessions in the main window: Save As writes a copy (database backup) that reopens with the
// same runs; reopening restores the rotor and the settings of the newest run; a run that was
// stopped is offered for resuming and resumes to completion; the recent-files list follows the
// sessions used, and a corrupt one gives a message (no crash) and leaves the list. A run whose
// process is gone shows as interrupted, in the list and in the message on opening.
#include <QAction>
#include <QFile>
#include <QMenu>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include <stop_token>

#include "rotorstudio/database/run_owner.hpp"
#include "rotorstudio/database/session.hpp"
#include "rotorstudio/database/statement.hpp"
#include "rotorstudio/study/study_service.hpp"
#include "rotorstudio/ui/main_window.hpp"
#include "rotorstudio/ui/recent_files.hpp"
#include "rotorstudio/ui/rotor_document.hpp"
#include "rotorstudio/ui/run_controller.hpp"
#include "rotorstudio/ui/runs_list.hpp"
#include "rotorstudio/ui/settings_panel.hpp"
#include "short_study.hpp"
#include "write_file.hpp"

using rotorstudio::ui::MainWindow;
using rotorstudio::ui::RunController;

namespace {

constexpr int kRunTimeoutMs = 60'000;
constexpr double kEditedLockNumber = 5.5;

QStringList runTexts(const MainWindow& window) {
  QStringList texts;
  for (int i = 0; i < window.runsList()->count(); ++i)
    texts << window.runsList()->item(i)->text();
  return texts;
}

}  // namespace

class TestSessions : public QObject {
  Q_OBJECT

 private slots:
  // One session for every test: a run of two generations with an edited rotor, stopped after
  // its initial population.
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QVERIFY(dir_.isValid());
    stopped_ = dir_.filePath(QStringLiteral("stopped.rotorstudy"));
    auto spec = rotorstudio::ui::testing::shortStudy(4, 2);
    spec.rotor.lock_number = kEditedLockNumber;
    auto session = rotorstudio::database::Session::create(stopped_.toStdString(), spec);
    std::stop_source stop;
    rotorstudio::study::StudyService(session).start(
        spec, rotorstudio::study::RunCallbacks([&stop](const rotorstudio::study::StudyProgress&) {
          stop.request_stop();
        }),
        stop.get_token());
    QCOMPARE(session.runs().back().status, std::string("stopped"));
  }

  void init() { rotorstudio::ui::RecentFiles().clear(); }

  void reopeningRestoresTheRotorAndTheSettings() {
    MainWindow window;
    QVERIFY(window.openSession(stopped_));
    QCOMPARE(window.rotorDocument()->rotor().lock_number, kEditedLockNumber);
    QCOMPARE(window.settingsPanel()->populationBox()->value(), 4);
    QCOMPARE(window.settingsPanel()->generationsBox()->value(), 2);
    QCOMPARE(window.settingsPanel()->study()->rotor.lock_number, kEditedLockNumber);
    QVERIFY(!window.isWindowModified());
  }

  void saveAsGivesASessionWithTheSameRuns() {
    MainWindow window;
    QVERIFY(window.openSession(stopped_));
    const QStringList runs = runTexts(window);
    QCOMPARE(runs.size(), 1);
    const QString copy = dir_.filePath(QStringLiteral("copy.rotorstudy"));
    QVERIFY2(window.saveSessionAs(copy), qPrintable(window.message()));
    QCOMPARE(window.sessionPath(), copy);
    QVERIFY(!window.saveSessionAs(copy));  // never written over
    QVERIFY(window.message().contains(QStringLiteral("already exists")));
    QVERIFY(!window.saveSessionAs(QStringLiteral("/nonexistent-dir/x.rotorstudy")));
    QVERIFY(window.message().contains(QStringLiteral("/nonexistent-dir/x.rotorstudy")));

    MainWindow reopened;
    QVERIFY(reopened.openSession(copy));
    QCOMPARE(runTexts(reopened), runs);
    QCOMPARE(reopened.rotorDocument()->rotor().lock_number, kEditedLockNumber);
  }

  void saveAsWithoutASessionCreatesOne() {
    MainWindow window;
    const QString path = dir_.filePath(QStringLiteral("fresh.rotorstudy"));
    QVERIFY2(window.saveSessionAs(path), qPrintable(window.message()));
    QVERIFY(QFile::exists(path));
    QCOMPARE(window.runsList()->count(), 0);
  }

  void aStoppedRunResumesToItsEnd() {
    const QString path = dir_.filePath(QStringLiteral("resume.rotorstudy"));
    QVERIFY(QFile::copy(stopped_, path));
    MainWindow window;
    window.show();
    QVERIFY(window.openSession(path));
    window.runsList()->selectRun(1);
    QVERIFY(window.resumeButton()->isEnabled());
    QSignalSpy finished(window.runController(), &RunController::finished);
    window.resumeButton()->click();
    QVERIFY(window.runController()->isRunning());
    QVERIFY(!window.resumeButton()->isEnabled());
    QVERIFY(finished.wait(kRunTimeoutMs));
    QCOMPARE(finished.at(0).at(0).value<rotorstudio::ui::RunSummary>().status,
             QStringLiteral("completed"));
    QCOMPARE(window.runsList()->count(), 1);  // the same run, continued
    QVERIFY2(window.runsList()->item(0)->text().contains(QStringLiteral("completed, gen. 2/2")),
             qPrintable(window.runsList()->item(0)->text()));
    QVERIFY(!window.resumeButton()->isEnabled());  // finished now
  }

  // The run's owner is this process as it would be if it had started at another time: a process
  // id given again by the system, the owner gone.
  void aRunWhoseProcessIsGoneShowsAsInterrupted() {
    const QString path = dir_.filePath(QStringLiteral("killed.rotorstudy"));
    {
      const auto spec = rotorstudio::ui::testing::shortStudy(4, 2);
      auto session = rotorstudio::database::Session::create(path.toStdString(), spec);
      const long long run = session.beginRun(spec, "key");
      rotorstudio::database::RunOwner gone = rotorstudio::database::RunOwner::self();
      gone.start_ticks += 1;
      rotorstudio::database::Statement(session.connection(),
                                       "UPDATE runs SET owner = ? WHERE id = ?")
          .bind(1, gone.text())
          .bind(2, run)
          .run();
    }
    MainWindow window;
    QVERIFY(window.openSession(path));
    QCOMPARE(window.runsList()->count(), 1);
    QVERIFY2(runTexts(window).at(0).contains(QStringLiteral("interrupted")),
             qPrintable(runTexts(window).at(0)));
    QVERIFY2(window.message().contains(QStringLiteral("interrupted")),
             qPrintable(window.message()));
    window.runsList()->selectRun(1);
    QVERIFY(window.resumeButton()->isEnabled());
  }

  void recentFilesFollowTheSessionsUsed() {
    MainWindow window;
    QVERIFY(window.openSession(stopped_));
    const QString second = dir_.filePath(QStringLiteral("second.rotorstudy"));
    QVERIFY(window.newSession(second));
    const QStringList files = window.recentFiles()->files();
    QCOMPARE(files.size(), 2);
    QCOMPARE(files.at(0), second);
    QCOMPARE(files.at(1), stopped_);
    QVERIFY(window.openSession(stopped_));  // moves to the front, once
    QCOMPARE(window.recentFiles()->files(), (QStringList{stopped_, second}));
    QStringList menu;
    for (QAction* a : window.recentMenu()->actions())
      menu << a->data().toString();
    QVERIFY(menu.size() >= 2);
    QCOMPARE(menu.mid(0, 2), (QStringList{stopped_, second}));
  }

  void aCorruptRecentSessionGivesAMessageAndLeavesTheList() {
    const QString corrupt = dir_.filePath(QStringLiteral("corrupt.rotorstudy"));
    QVERIFY(rotorstudio::ui::testing::writeFile(corrupt,
                                                rotorstudio::ui::testing::corruptSessionBytes()));
    MainWindow window;
    window.recentFiles()->add(corrupt);
    QVERIFY(!window.openSession(corrupt));
    QVERIFY(window.message().contains(corrupt));
    QVERIFY(!window.recentFiles()->files().contains(corrupt));
    QVERIFY(window.openSession(stopped_));  // the window still works
  }

 private:
  QTemporaryDir dir_;
  QString stopped_;
};

QTEST_MAIN(TestSessions)
#include "test_sessions.moc"
