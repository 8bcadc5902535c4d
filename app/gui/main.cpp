// rotorstudio: the desktop application (docs/interfaces.md).
//   rotorstudio [FILE.rotorstudy]                  open a study session (runs kept in memory
//                                                  when no file is given)
//   rotorstudio --screenshot OUT.png [--run-demo] [--tab NAME]
//                                                  render the main window to a PNG (after a short
//                                                  demo run, showing tab NAME) and exit
#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QEventLoop>
#include <QTemporaryDir>
#include <QTimer>

#include <cstdio>
#include <cstdlib>

#include "rotorstudio/numerics/heap_retention.hpp"
#include "rotorstudio/ui/fan_plot.hpp"
#include "rotorstudio/ui/main_window.hpp"
#include "rotorstudio/ui/plot_refresher.hpp"
#include "rotorstudio/ui/recent_files.hpp"
#include "rotorstudio/ui/run_controller.hpp"
#include "rotorstudio/ui/screenshot.hpp"
#include "rotorstudio/version.hpp"

namespace {

constexpr int kDemoTimeoutMs = 300'000;

// With no display server, a screenshot still renders, and --help and --version still print, on
// Qt's offscreen platform (QApplication aborts without a display otherwise).
void chooseOffscreenWithoutDisplay(int argc, char** argv) {
  bool needs_no_window = false;
  for (int i = 1; i < argc; ++i) {
    const QByteArray arg(argv[i]);
    if (arg.startsWith("--screenshot") || arg == "--help" || arg == "-h" || arg == "-?" ||
        arg == "--help-all" || arg == "--version" || arg == "-v")
      needs_no_window = true;
  }
  const bool display = std::getenv("DISPLAY") || std::getenv("WAYLAND_DISPLAY");
  if (needs_no_window && !display && !std::getenv("QT_QPA_PLATFORM")) {
    setenv("QT_QPA_PLATFORM", "offscreen", 0);
  }
}

// Runs the demo study in `window` and waits for it with an event loop (the plots and the status
// bar update as in a real session). Returns false when it did not start or did not end in time.
bool runDemo(rotorstudio::ui::MainWindow& window) {
  window.show();
  QEventLoop loop;
  QObject::connect(window.runController(), &rotorstudio::ui::RunController::finished, &loop,
                   &QEventLoop::quit);
  QTimer::singleShot(kDemoTimeoutMs, &loop, &QEventLoop::quit);
  if (!window.startDemoRun())
    return false;
  loop.exec();
  if (window.runController()->isRunning()) {
    window.runController()->stopAndWait();
    return false;
  }
  // The fan plot of the best design is computed in the background after the run.
  while (window.fanPlot()->isComputing()) {
    QEventLoop fan;
    QObject::connect(window.fanPlot(), &rotorstudio::ui::FanPlot::computed, &fan,
                     &QEventLoop::quit);
    fan.exec();
  }
  window.plotRefresher()->refresh();
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  rotorstudio::numerics::retainFreedHeap();
  chooseOffscreenWithoutDisplay(argc, argv);
  QApplication app(argc, argv);
  QApplication::setApplicationName(QStringLiteral("RotorStudio"));
  QApplication::setApplicationVersion(QString::fromLatin1(rotorstudio::kVersion));

  QCommandLineParser parser;
  parser.setApplicationDescription(QStringLiteral("Helicopter rotor vibration-reduction studies"));
  parser.addHelpOption();
  parser.addVersionOption();
  const QCommandLineOption screenshot(QStringLiteral("screenshot"),
                                      QStringLiteral("Render the main window to FILE and exit."),
                                      QStringLiteral("FILE"));
  const QCommandLineOption run_demo(
      QStringLiteral("run-demo"),
      QStringLiteral("With --screenshot: run a short demo optimization first (case II, "
                     "quasi-steady aerodynamics, population 4, 2 generations)."));
  const QCommandLineOption tab(
      QStringLiteral("tab"),
      QStringLiteral("With --screenshot: show the tab NAME (plots, rotor, ...) in front."),
      QStringLiteral("NAME"));
  parser.addOption(screenshot);
  parser.addOption(run_demo);
  parser.addOption(tab);
  parser.addPositionalArgument(QStringLiteral("session"),
                               QStringLiteral("A study session (*.rotorstudy) to open."),
                               QStringLiteral("[FILE.rotorstudy]"));
  if (!parser.parse(QApplication::arguments())) {
    std::fprintf(stderr, "rotorstudio: %s\n", qPrintable(parser.errorText()));
    return 2;
  }
  if (parser.isSet(QStringLiteral("help")))
    parser.showHelp(0);
  if (parser.isSet(QStringLiteral("version")))
    parser.showVersion();
  const QStringList files = parser.positionalArguments();
  if (files.size() > 1) {
    std::fprintf(stderr, "rotorstudio: give at most one session file\n");
    return 2;
  }
  if ((parser.isSet(run_demo) || parser.isSet(tab)) && !parser.isSet(screenshot)) {
    std::fprintf(stderr, "rotorstudio: --run-demo and --tab go with --screenshot FILE\n");
    return 2;
  }

  // The demo of a window without a session runs into a temporary one, so its runs list shows it.
  QTemporaryDir demo_dir(QDir::tempPath() + QStringLiteral("/rotorstudio-demo-XXXXXX"));
  rotorstudio::ui::MainWindow window;
  const QString demo_session = demo_dir.filePath(QStringLiteral("demo.rotorstudy"));
  if (parser.isSet(run_demo) && files.isEmpty() && demo_dir.isValid()) {
    window.newSession(demo_session);
    window.recentFiles()->remove(demo_session);  // a temporary file: not worth remembering
  }
  if (!files.isEmpty() && !window.openSession(files.front()) && parser.isSet(screenshot)) {
    std::fprintf(stderr, "rotorstudio: %s\n", qPrintable(window.message()));
    return 2;
  }
  if (parser.isSet(screenshot)) {
    if (parser.isSet(run_demo) && !runDemo(window)) {
      std::fprintf(stderr, "rotorstudio: the demo run did not finish: %s\n",
                   qPrintable(window.message()));
      return 1;
    }
    if (parser.isSet(tab) && !window.showTab(parser.value(tab))) {
      std::fprintf(stderr, "rotorstudio: --tab: no tab named \"%s\"\n",
                   qPrintable(parser.value(tab)));
      return 2;
    }
    const QString error = rotorstudio::ui::saveScreenshot(window, parser.value(screenshot));
    if (!error.isEmpty()) {
      std::fprintf(stderr, "rotorstudio: %s\n", qPrintable(error));
      return 1;
    }
    return 0;
  }
  window.show();
  return QApplication::exec();
}
