// The app's command line on a machine with no display: `rotorstudio --help`
// and `--version` print and exit 0 instead of aborting in QApplication (exit code 134). A
// screenshot with `--explore-best` evaluates the run's best first: with no run to take it from it
// fails naming why, and the demo's Explore screenshot is written.
#include <QFileInfo>
#include <QImage>
#include <QProcess>
#include <QProcessEnvironment>
#include <QTemporaryDir>
#include <QtTest>

#include "rotorstudio/database/session.hpp"
#include "short_study.hpp"

namespace {

struct Outcome {
  int exit_code = -1;
  QString err;
};

// Runs the GUI binary with `arguments` on the offscreen platform.
Outcome runGui(const QStringList& arguments) {
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
  QProcess app;
  app.setProcessEnvironment(env);
  app.start(QStringLiteral(ROTORSTUDIO_GUI_BINARY), arguments);
  if (!app.waitForFinished(90'000) || app.exitStatus() != QProcess::NormalExit)
    return {};
  return {app.exitCode(), QString::fromUtf8(app.readAllStandardError())};
}

}  // namespace

class TestGuiCommandLine : public QObject {
  Q_OBJECT

 private slots:
  void helpAndVersionPrintWithoutADisplay() {
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    for (const char* name : {"DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM"})
      env.remove(QString::fromLatin1(name));
    for (const QString& flag : {QStringLiteral("--help"), QStringLiteral("--version")}) {
      QProcess app;
      app.setProcessEnvironment(env);
      app.start(QStringLiteral(ROTORSTUDIO_GUI_BINARY), {flag});
      QVERIFY(app.waitForFinished(30'000));
      QCOMPARE(app.exitStatus(), QProcess::NormalExit);
      QCOMPARE(app.exitCode(), 0);
      const QString out = QString::fromUtf8(app.readAllStandardOutput());
      QVERIFY2(out.contains(QStringLiteral("rotorstudio")) ||
                   out.contains(QStringLiteral("RotorStudio")),
               qPrintable(flag + QStringLiteral(": ") + out));
    }
  }

  void exploreBestNeedsAScreenshotAndARun() {
    const Outcome alone = runGui({QStringLiteral("--explore-best")});
    QCOMPARE(alone.exit_code, 2);
    QVERIFY2(alone.err.contains(QStringLiteral("--screenshot")), qPrintable(alone.err));

    QTemporaryDir dir;
    const QString empty = dir.filePath(QStringLiteral("empty.rotorstudy"));
    rotorstudio::database::Session::create(empty.toStdString(),
                                           rotorstudio::ui::testing::shortStudy(4, 1));
    const QString shot = dir.filePath(QStringLiteral("shot.png"));
    const Outcome no_run =
        runGui({empty, QStringLiteral("--screenshot"), shot, QStringLiteral("--explore-best")});
    QCOMPARE(no_run.exit_code, 1);
    QVERIFY2(no_run.err.contains(QStringLiteral("--explore-best: Select a run")),
             qPrintable(no_run.err));
    QVERIFY(!QFileInfo::exists(shot));
  }

  void theDemoScreenshotOfExploreIsWritten() {
    QTemporaryDir dir;
    const QString shot = dir.filePath(QStringLiteral("explore.png"));
    const Outcome demo = runGui({QStringLiteral("--screenshot"), shot, QStringLiteral("--run-demo"),
                                 QStringLiteral("--tab"), QStringLiteral("explore")});
    QVERIFY2(demo.exit_code == 0, qPrintable(demo.err));
    QVERIFY(!QImage(shot).isNull());
  }
};

QTEST_GUILESS_MAIN(TestGuiCommandLine)
#include "test_gui_command_line.moc"
