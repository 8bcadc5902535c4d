// The app's command line on a machine with no display (issue 35, item 10): `rotorstudio --help`
// and `--version` print and exit 0 instead of aborting in QApplication (exit code 134).
#include <QProcess>
#include <QProcessEnvironment>
#include <QtTest>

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
};

QTEST_GUILESS_MAIN(TestGuiCommandLine)
#include "test_gui_command_line.moc"
