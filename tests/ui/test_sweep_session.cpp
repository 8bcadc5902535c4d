// Sweeps in the study session: a sweep the Sweep tab computes is stored in the open session file
// and shown again when the session is reopened (the last one stored); one computed with no
// session file is kept until Save session as writes it into the new file; a session without
// sweeps shows none, and one that started with another session open is not stored.
#include <qwt_plot_curve.h>

#include <QComboBox>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include "answer_question.hpp"
#include "rotorstudio/database/session.hpp"
#include "rotorstudio/ui/main_window.hpp"
#include "rotorstudio/ui/recent_files.hpp"
#include "rotorstudio/ui/sweep_panel.hpp"
#include "rotorstudio/ui/sweep_plot.hpp"
#include "short_study.hpp"

using namespace rotorstudio;
using rotorstudio::ui::MainWindow;

namespace {

// What the Sweep tab announces at the end of a sweep (SweepPanel::computed): two designs, three
// CT/sigma points, one of them failed.
database::SweepRecord computedSweep() {
  database::SweepRecord s;
  s.parameter = study::SweepParameter::CtOverSigma;
  s.model = "Linear (Drees) inflow, quasi-steady aerodynamics";
  for (const double scale : {1.0, 0.9}) {
    database::SweepCurveRecord c{
        scale == 1.0 ? "baseline" : "best of run 1", {0.0108 * scale, 0.0268, 0.00615, 1.0}, {}};
    for (const double ct : {0.06, 0.07, 0.08}) {
      database::SweepPointRecord p;
      p.value = ct;
      p.converged = !(scale == 1.0 && ct == 0.08);
      p.failure = p.converged ? "" : "the trim did not converge";
      if (p.converged) {
        p.amplitude = {1e-3 * ct, 2e-3, 3e-3 * scale, 4e-4, 5e-4, 6e-4};
        p.normalized = {0.01 * ct, 0.02, 0.03 * scale, 0.1, 0.2 * ct, 0.3};
      }
      p.wall_ms = 80.0;
      c.points.push_back(p);
    }
    s.curves.push_back(std::move(c));
  }
  return s;
}

void expectShown(const MainWindow& window, const database::SweepRecord& expected) {
  const ui::SweepPlot* plot = window.sweepPanel()->plot();
  QVERIFY(!plot->isEmptyShown());
  QCOMPARE(plot->sweep().parameter, expected.parameter);
  QCOMPARE(plot->sweep().curves.size(), expected.curves.size());
  QCOMPARE(plot->curveCount(), expected.curves.size() * 6);
  for (std::size_t c = 0; c < expected.curves.size(); ++c) {
    QCOMPARE(plot->sweep().curves[c].label, expected.curves[c].label);
    for (std::size_t k = 0; k < expected.curves[c].points.size(); ++k) {
      const database::SweepPointRecord& e = expected.curves[c].points[k];
      const database::SweepPointRecord& got = plot->sweep().curves[c].points[k];
      QCOMPARE(got.value, e.value);
      QCOMPARE(got.converged, e.converged);
      QVERIFY(got.normalized == e.normalized);
      QCOMPARE(plot->curve(c, loads::kMy)->sample(static_cast<int>(k)).x(), e.value);
    }
  }
  QCOMPARE(plot->failedPoints().size(), 1);
}

}  // namespace

class TestSweepSession : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QVERIFY(dir_.isValid());
  }
  void init() { ui::RecentFiles().clear(); }

  void aSweepIsStoredAndShownWhenTheSessionIsReopened() {
    const QString path = dir_.filePath(QStringLiteral("swept.rotorstudy"));
    database::Session::create(path.toStdString(), ui::testing::shortStudy(4, 1));
    const database::SweepRecord sweep = computedSweep();
    {
      MainWindow window;
      QVERIFY(window.openSession(path));
      QVERIFY(window.sweepPanel()->plot()->isEmptyShown());  // no sweep stored yet
      emit window.sweepPanel()->started();
      window.sweepPanel()->showMessage(QStringLiteral("Swept 2 designs"), false);
      emit window.sweepPanel()->computed(sweep);
      QVERIFY2(window.sweepPanel()->message().contains(
                   QStringLiteral("Stored in swept.rotorstudy as sweep 1")),
               qPrintable(window.sweepPanel()->message()));
    }
    {
      auto reader = database::Session::open(path.toStdString(), true);
      QCOMPARE(reader.sweeps().size(), std::size_t{1});
    }
    MainWindow reopened;
    QVERIFY(reopened.openSession(path));
    expectShown(reopened, sweep);
    QVERIFY2(
        reopened.sweepPanel()->message().startsWith(QStringLiteral("Sweep 1 of swept.rotorstudy")),
        qPrintable(reopened.sweepPanel()->message()));
    QVERIFY(reopened.sweepPanel()->failedText().contains(QStringLiteral("C_T/\u03c3 0.08")));
    QCOMPARE(reopened.sweepPanel()->parameterBox()->currentData().toInt(),
             static_cast<int>(study::SweepParameter::CtOverSigma));
    // Another session, without sweeps, shows none.
    const QString other = dir_.filePath(QStringLiteral("other.rotorstudy"));
    database::Session::create(other.toStdString(), ui::testing::shortStudy(4, 1));
    QVERIFY(reopened.openSession(other));
    QVERIFY(reopened.sweepPanel()->plot()->isEmptyShown());
    // A sweep that started with another session open is not stored in this one.
    QVERIFY(reopened.openSession(path));
    emit reopened.sweepPanel()->started();
    QVERIFY(reopened.openSession(other));
    emit reopened.sweepPanel()->computed(sweep);
    QVERIFY2(
        reopened.sweepPanel()->message().contains(QStringLiteral("Not stored: another session")),
        qPrintable(reopened.sweepPanel()->message()));
    QVERIFY(database::Session::open(other.toStdString(), true).sweeps().empty());
  }

  void closingOverASweepWithoutASessionFileAsksFirst() {
    MainWindow window;
    window.show();
    emit window.sweepPanel()->started();
    emit window.sweepPanel()->computed(computedSweep());
    bool asked = false;
    ui::testing::answerNextQuestion(QMessageBox::Cancel, &asked);
    QVERIFY(!window.close());
    QVERIFY(asked);
    asked = false;
    ui::testing::answerNextQuestion(QMessageBox::Discard, &asked);
    QVERIFY(window.close());
    QVERIFY(asked);
  }

  void aSweepWithoutASessionFileGoesIntoSaveAs() {
    MainWindow window;
    const database::SweepRecord sweep = computedSweep();
    emit window.sweepPanel()->started();
    emit window.sweepPanel()->computed(sweep);
    QVERIFY2(window.sweepPanel()->message().contains(QStringLiteral("Kept in memory")),
             qPrintable(window.sweepPanel()->message()));
    const QString path = dir_.filePath(QStringLiteral("saved.rotorstudy"));
    QVERIFY(window.saveSessionAs(path));
    QVERIFY2(window.sweepPanel()->message().contains(QStringLiteral("Stored in saved.rotorstudy")),
             qPrintable(window.sweepPanel()->message()));
    auto reader = database::Session::open(path.toStdString(), true);
    const std::vector<database::SweepRecord> stored = reader.sweeps();
    QCOMPARE(stored.size(), std::size_t{1});
    QCOMPARE(stored.front().curves.size(), std::size_t{2});
    QCOMPARE(stored.front().curves[1].label, std::string("best of run 1"));
  }

 private:
  QTemporaryDir dir_;
};

QTEST_MAIN(TestSweepSession)
#include "test_sweep_session.moc"
