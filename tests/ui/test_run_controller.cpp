// RunController with real short studies: one snapshot per generation delivered on the GUI thread,
// runs written to a session file, a stop that ends a run within a deadline with its thread
// finished and deleted, and errors in the worker delivered as a signal.
#include <QElapsedTimer>
#include <QPointer>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QThread>
#include <QtTest>

#include <vector>

#include "rotorstudio/database/session.hpp"
#include "rotorstudio/ui/run_controller.hpp"
#include "short_study.hpp"
#include "write_file.hpp"

using rotorstudio::ui::RunController;
using rotorstudio::ui::RunSnapshot;
using rotorstudio::ui::RunSummary;
using rotorstudio::ui::testing::shortStudy;

namespace {

constexpr int kRunTimeoutMs = 60'000;

// What a run delivered, recorded by slots on the receiving thread.
struct Recorder {
  std::vector<RunSnapshot> snapshots;
  bool all_on_gui_thread = true;
  QThread* gui = QThread::currentThread();

  void connectTo(RunController& c) {
    QObject::connect(&c, &RunController::generationCompleted, &c, [this](const RunSnapshot& s) {
      all_on_gui_thread = all_on_gui_thread && QThread::currentThread() == gui;
      snapshots.push_back(s);
    });
  }
};

RunSummary summaryOf(const QSignalSpy& finished) {
  return finished.at(0).at(0).value<RunSummary>();
}

}  // namespace

class TestRunController : public QObject {
  Q_OBJECT

 private slots:
  void deliversOneSnapshotPerGenerationOnTheGuiThread() {
    RunController controller;
    Recorder recorder;
    recorder.connectTo(controller);
    QSignalSpy finished(&controller, &RunController::finished);
    QSignalSpy failed(&controller, &RunController::failed);
    QVERIFY(controller.start(shortStudy(4, 1)));
    QVERIFY(controller.isRunning());
    QPointer<QThread> thread = controller.workerThread();
    QVERIFY(thread != nullptr);
    QVERIFY(thread != QThread::currentThread());
    QSignalSpy thread_destroyed(thread.data(), &QObject::destroyed);

    QVERIFY(finished.wait(kRunTimeoutMs));
    QCOMPARE(failed.count(), 0);
    QCOMPARE(summaryOf(finished).status, QStringLiteral("completed"));
    QCOMPARE(summaryOf(finished).generations, 1);
    QVERIFY(!controller.isRunning());
    QVERIFY(recorder.all_on_gui_thread);
    QCOMPARE(recorder.snapshots.size(), std::size_t{2});
    QCOMPARE(recorder.snapshots[0].generation, 0);
    QCOMPARE(recorder.snapshots[1].generation, 1);
    const RunSnapshot& last = recorder.snapshots.back();
    QCOMPARE(last.generations, 1);
    QCOMPARE(last.total_evaluations, std::size_t{4 + 2 * 6});
    QVERIFY(last.best_objective <= recorder.snapshots[0].best_objective);
    QVERIFY(!last.baseline.empty());
    QVERIFY(!last.best.empty());
    QCOMPARE(last.best.flap.size(), last.best.psi_deg.size());
    QCOMPARE(last.baseline.Fz.size(), last.baseline.psi_deg.size());
    QTRY_VERIFY_WITH_TIMEOUT(thread.isNull(), 5000);  // finished, then deleteLater
    QCOMPARE(thread_destroyed.count(), 1);
  }

  void writesTheRunToASessionFile() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("s.rotorstudy"));
    RunController controller;
    Recorder recorder;
    recorder.connectTo(controller);
    QSignalSpy started(&controller, &RunController::runStarted);
    QSignalSpy finished(&controller, &RunController::finished);
    QVERIFY(controller.start(shortStudy(4, 1), path));
    QVERIFY(finished.wait(kRunTimeoutMs));
    const RunSummary summary = summaryOf(finished);
    QCOMPARE(summary.status, QStringLiteral("completed"));
    QCOMPARE(started.count(), 1);
    QCOMPARE(started.at(0).at(0).toLongLong(), summary.run_id);
    QCOMPARE(recorder.snapshots.size(), std::size_t{2});
    QVERIFY(!recorder.snapshots.back().best.empty());  // read back from the session

    auto session = rotorstudio::database::Session::open(path.toStdString(), true);
    const auto runs = session.runs();
    QCOMPARE(runs.size(), std::size_t{1});
    QCOMPARE(runs[0].id, summary.run_id);
    QCOMPARE(QString::fromStdString(runs[0].status), QStringLiteral("completed"));
    QCOMPARE(session.generations(runs[0].id).size(), std::size_t{2});
    const auto responses = session.responses(runs[0].id);
    QVERIFY(!responses.empty());
    QCOMPARE(QString::fromStdString(responses.front().label), QStringLiteral("baseline"));
  }

  void stopEndsARunWithinADeadlineAndKeepsIt() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("stop.rotorstudy"));
    RunController controller;
    QSignalSpy generations(&controller, &RunController::generationCompleted);
    QSignalSpy finished(&controller, &RunController::finished);
    QVERIFY(controller.start(shortStudy(8, 50), path));
    QVERIFY(!controller.start(shortStudy(4, 1)));  // one run at a time
    QPointer<QThread> thread = controller.workerThread();
    QSignalSpy thread_finished(thread.data(), &QThread::finished);
    QSignalSpy thread_destroyed(thread.data(), &QObject::destroyed);
    QVERIFY(generations.wait(kRunTimeoutMs));

    QElapsedTimer clock;
    clock.start();
    controller.requestStop();
    QVERIFY(finished.wait(20'000));
    QVERIFY2(clock.elapsed() < 20'000, "the stop took too long");
    QCOMPARE(summaryOf(finished).status, QStringLiteral("stopped"));
    QTRY_COMPARE_WITH_TIMEOUT(thread_finished.count(), 1, 5000);
    QTRY_COMPARE_WITH_TIMEOUT(thread_destroyed.count(), 1, 5000);
    QVERIFY(thread.isNull());

    auto session = rotorstudio::database::Session::open(path.toStdString(), true);
    const auto run = session.run(summaryOf(finished).run_id);
    QCOMPARE(QString::fromStdString(run.status), QStringLiteral("stopped"));
    QVERIFY(run.last_generation >= 0);
    QVERIFY(run.last_generation < 50);
  }

  void destroyingTheControllerStopsAndJoinsTheRun() {
    auto* controller = new RunController;
    QSignalSpy generations(controller, &RunController::generationCompleted);
    QVERIFY(controller->start(shortStudy(8, 50)));
    QPointer<QThread> thread = controller->workerThread();
    QVERIFY(generations.wait(kRunTimeoutMs));
    QElapsedTimer clock;
    clock.start();
    delete controller;
    QVERIFY(clock.elapsed() < 20'000);
    QVERIFY(thread.isNull());
  }

  void aCorruptSessionFileFailsWithAMessage() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("corrupt.rotorstudy"));
    QVERIFY(
        rotorstudio::ui::testing::writeFile(path, rotorstudio::ui::testing::corruptSessionBytes()));
    RunController controller;
    QSignalSpy failed(&controller, &RunController::failed);
    QSignalSpy finished(&controller, &RunController::finished);
    QVERIFY(controller.start(shortStudy(4, 1), path));
    QVERIFY(finished.wait(kRunTimeoutMs));
    QCOMPARE(failed.count(), 1);
    QVERIFY2(failed.at(0).at(0).toString().contains(path),
             qPrintable(failed.at(0).at(0).toString()));
    QCOMPARE(summaryOf(finished).status, QStringLiteral("failed"));
    QVERIFY(!controller.isRunning());
  }

  void anInvalidStudyFailsWithAMessage() {
    auto spec = shortStudy(4, 1);
    spec.variables[0].lower = 2.0 * spec.variables[0].upper;
    RunController controller;
    QSignalSpy failed(&controller, &RunController::failed);
    QSignalSpy finished(&controller, &RunController::finished);
    QVERIFY(controller.start(spec));
    QVERIFY(finished.wait(kRunTimeoutMs));
    QCOMPARE(failed.count(), 1);
    QVERIFY(failed.at(0).at(0).toString().contains(QStringLiteral("lower bound")));
  }
};

QTEST_MAIN(TestRunController)
#include "test_run_controller.moc"
