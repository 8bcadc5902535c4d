// The main window under the offscreen platform: it builds, shows a Qwt plot, and renders to a
// non-blank image.
#include <qwt_plot.h>
#include <qwt_text.h>

#include <QAbstractButton>
#include <QAction>
#include <QApplication>
#include <QImage>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QSet>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>

#include <utility>

#include "answer_question.hpp"
#include "rotorstudio/ui/main_window.hpp"
#include "rotorstudio/ui/rotor_document.hpp"
#include "rotorstudio/ui/rotor_form.hpp"
#include "rotorstudio/ui/rotor_value_key.hpp"
#include "rotorstudio/ui/screenshot.hpp"

using rotorstudio::ui::testing::answerNextQuestion;

class TestMainWindow : public QObject {
  Q_OBJECT

 private slots:
  void hasConvergencePlot() {
    rotorstudio::ui::MainWindow window;
    auto* plot = window.findChild<QwtPlot*>(QStringLiteral("convergencePlot"));
    QVERIFY(plot != nullptr);
    QCOMPARE(plot->title().text(), QStringLiteral("GA convergence"));
  }

  // The File menu's items answer the platform's standard shortcuts, and every one has a
  // shortcut: Ctrl+Shift+S and Ctrl+Q where the platform has none for Save As and Quit.
  void fileMenuHasTheStandardShortcuts() {
    rotorstudio::ui::MainWindow window;
    auto* file = window.findChild<QMenu*>(QStringLiteral("fileMenu"));
    QVERIFY(file != nullptr);
    QMap<QString, QKeySequence> shortcut;
    for (QAction* action : file->actions())
      shortcut[action->text().remove(QLatin1Char('&'))] = action->shortcut();
    const auto expected = [](QKeySequence::StandardKey key, const char* fallback) {
      const QKeySequence standard(key);
      return standard.isEmpty() ? QKeySequence(QString::fromLatin1(fallback)) : standard;
    };
    const QList<std::pair<QString, QKeySequence>> items{
        {QStringLiteral("New session..."), expected(QKeySequence::New, "Ctrl+N")},
        {QStringLiteral("Open session..."), expected(QKeySequence::Open, "Ctrl+O")},
        {QStringLiteral("Save session as..."), expected(QKeySequence::SaveAs, "Ctrl+Shift+S")},
        {QStringLiteral("Export rotor..."), expected(QKeySequence::Save, "Ctrl+S")},
        {QStringLiteral("Quit"), expected(QKeySequence::Quit, "Ctrl+Q")}};
    for (const auto& [text, keys] : items) {
      QVERIFY2(!shortcut.value(text).isEmpty(), qPrintable(text + QStringLiteral(": none")));
      QCOMPARE(shortcut.value(text), keys);
    }
  }

  // Alt+letter reaches one place: the menus' and the tabs' mnemonics are distinct.
  void mnemonicsAreDistinct() {
    rotorstudio::ui::MainWindow window;
    QStringList texts;
    for (QAction* menu : window.menuBar()->actions())
      texts << menu->text();
    auto* tabs = window.findChild<QTabWidget*>(QStringLiteral("mainTabs"));
    QVERIFY(tabs != nullptr);
    for (int i = 0; i < tabs->count(); ++i)
      texts << tabs->tabText(i);
    QSet<QChar> seen;
    for (const QString& text : texts) {
      const qsizetype at = text.indexOf(QLatin1Char('&'));
      QVERIFY2(at >= 0 && at + 1 < text.size(), qPrintable(text + QStringLiteral(": no mnemonic")));
      const QChar key = text.at(at + 1).toLower();
      QVERIFY2(!seen.contains(key),
               qPrintable(text + QStringLiteral(": Alt+") + key + QStringLiteral(" is taken")));
      seen.insert(key);
    }
    // Alt+X brings the Explore tab to the front at the first press, Alt+S the Sweep tab, Alt+P
    // the Plots tab.
    window.show();
    QVERIFY(QTest::qWaitForWindowActive(&window));
    QTest::keyClick(&window, Qt::Key_X, Qt::AltModifier);
    QCOMPARE(tabs->tabText(tabs->currentIndex()).remove(QLatin1Char('&')),
             QStringLiteral("Explore"));
    QTest::keyClick(&window, Qt::Key_S, Qt::AltModifier);
    QCOMPARE(tabs->tabText(tabs->currentIndex()).remove(QLatin1Char('&')), QStringLiteral("Sweep"));
    QTest::keyClick(&window, Qt::Key_P, Qt::AltModifier);
    QCOMPARE(tabs->tabText(tabs->currentIndex()).remove(QLatin1Char('&')), QStringLiteral("Plots"));
  }

  void closingWithUnsavedRotorEditsAsksFirst() {
    using rotorstudio::ui::RotorForm;
    using rotorstudio::ui::RotorValueKey;
    rotorstudio::ui::MainWindow window;
    window.show();
    // Clean: closes without a question.
    bool asked = false;
    answerNextQuestion(QMessageBox::Cancel, &asked);
    QVERIFY(window.close());
    QVERIFY(!asked);
    window.show();
    const double lock = window.rotorDocument()->rotor().lock_number;
    QCOMPARE(window.rotorDocument()->setValue(
                 RotorValueKey::parameter(RotorForm::indexOf(QStringLiteral("lock_number"))),
                 lock + 0.01),
             QString());
    answerNextQuestion(QMessageBox::Cancel, &asked);
    QVERIFY(!window.close());  // Cancel: the window and the edit stay
    QVERIFY(asked);
    QVERIFY(window.isVisible());
    QCOMPARE(window.rotorDocument()->rotor().lock_number, lock + 0.01);
    asked = false;
    answerNextQuestion(QMessageBox::Discard, &asked);
    QVERIFY(window.close());
    QVERIFY(asked);
  }

  void screenshotIsNotBlank() {
    rotorstudio::ui::MainWindow window;
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("shot.png"));
    QCOMPARE(rotorstudio::ui::saveScreenshot(window, path), QString());
    QImage image(path);
    QVERIFY(!image.isNull());
    QVERIFY(image.width() > 200 && image.height() > 200);
    QSet<QRgb> colours;
    for (int y = 0; y < image.height(); y += 7) {
      for (int x = 0; x < image.width(); x += 7)
        colours.insert(image.pixel(x, y));
    }
    QVERIFY2(colours.size() > 3, "the screenshot is blank");
  }

  void screenshotToUnwritablePathReportsTheFile() {
    rotorstudio::ui::MainWindow window;
    const QString path = QStringLiteral("/nonexistent-dir/shot.png");
    const QString error = rotorstudio::ui::saveScreenshot(window, path);
    QVERIFY(error.contains(path));
  }
};

QTEST_MAIN(TestMainWindow)
#include "test_main_window.moc"
