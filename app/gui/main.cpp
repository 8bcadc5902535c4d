// rotorstudio: the desktop application (docs/interfaces.md).
//   rotorstudio [FILE.rotorstudy]                  open a study session (runs kept in memory
//                                                  when no file is given)
//   rotorstudio [FILE.rotorstudy] --screenshot OUT.png [--run-demo] [--explore-best]
//               [--explore-inflow KEY] [--explore-view NAME] [--sweep] [--tab NAME]
//                                                  render the main window to a PNG (after a short
//                                                  demo run; with the run's best evaluated in the
//                                                  Explore tab, with inflow KEY, its view NAME in
//                                                  front; with the Sweep tab's sweep run; showing
//                                                  tab NAME) and exit, once what it shows is
//                                                  computed
#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QEventLoop>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTimer>

#include <cstdio>
#include <cstdlib>

#include "rotorstudio/numerics/heap_retention.hpp"
#include "rotorstudio/ui/choice_box.hpp"
#include "rotorstudio/ui/design_evaluator.hpp"
#include "rotorstudio/ui/explore_panel.hpp"
#include "rotorstudio/ui/fan_plot.hpp"
#include "rotorstudio/ui/main_window.hpp"
#include "rotorstudio/ui/plot_refresher.hpp"
#include "rotorstudio/ui/recent_files.hpp"
#include "rotorstudio/ui/run_controller.hpp"
#include "rotorstudio/ui/screenshot.hpp"
#include "rotorstudio/ui/sensitivity_panel.hpp"
#include "rotorstudio/ui/sweep_panel.hpp"
#include "rotorstudio/ui/sweep_runner.hpp"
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

// Waits for the fan plot's sweep of the design shown (computed in the background), then redraws
// the plots that changed.
void waitForFanPlot(rotorstudio::ui::MainWindow& window) {
  while (window.fanPlot()->isComputing()) {
    QEventLoop fan;
    QObject::connect(window.fanPlot(), &rotorstudio::ui::FanPlot::computed, &fan,
                     &QEventLoop::quit);
    fan.exec();
  }
  window.plotRefresher()->refresh();
}

// Cross-evaluates the best design of the run shown against its baseline in the Explore tab (with
// the inflow chosen there, the run's own at first) and waits for it. Returns false, with the
// reason in `error`, when there is no run's best or the evaluation failed.
bool exploreBest(rotorstudio::ui::MainWindow& window, QString* error) {
  rotorstudio::ui::ExplorePanel* explore = window.explorePanel();
  rotorstudio::ui::DesignEvaluator* evaluator = explore->evaluator();
  QEventLoop loop;
  bool failed = false;
  QObject::connect(evaluator, &rotorstudio::ui::DesignEvaluator::finished, &loop,
                   &QEventLoop::quit);
  QObject::connect(evaluator, &rotorstudio::ui::DesignEvaluator::failed, &loop, [&] {
    failed = true;
    loop.quit();
  });
  QObject::connect(evaluator, &rotorstudio::ui::DesignEvaluator::cancelled, &loop, [&] {
    failed = true;
    loop.quit();
  });
  QTimer::singleShot(kDemoTimeoutMs, &loop, [&] {
    failed = true;
    loop.quit();
  });
  if (!explore->crossEvaluate()) {
    *error = explore->message();
    return false;
  }
  loop.exec();
  if (failed || evaluator->isBusy()) {
    evaluator->cancel();
    *error = explore->message();
    return false;
  }
  window.plotRefresher()->refresh();
  return true;
}

// Runs the Sweep tab's sweep as it is set (its default range; the baseline and the run's best) and
// waits for it. Returns false, with the reason in `error`, when it did not start or end.
bool runSweep(rotorstudio::ui::MainWindow& window, QString* error) {
  rotorstudio::ui::SweepPanel* sweep = window.sweepPanel();
  rotorstudio::ui::SweepRunner* runner = sweep->runner();
  QEventLoop loop;
  bool ended = false;
  QObject::connect(runner, &rotorstudio::ui::SweepRunner::finished, &loop, [&] {
    ended = true;
    loop.quit();
  });
  QObject::connect(runner, &rotorstudio::ui::SweepRunner::failed, &loop, &QEventLoop::quit);
  QObject::connect(runner, &rotorstudio::ui::SweepRunner::cancelled, &loop, &QEventLoop::quit);
  QTimer::singleShot(kDemoTimeoutMs, &loop, &QEventLoop::quit);
  if (!sweep->start()) {
    *error = sweep->message();
    return false;
  }
  loop.exec();
  if (!ended) {
    sweep->cancel();
    *error = sweep->message();
    return false;
  }
  return true;
}

// Computes the Explore tab's sensitivities of its hand design and waits for them. Returns false,
// with the reason in `error`, when they did not start or end.
bool computeSensitivities(rotorstudio::ui::MainWindow& window, QString* error) {
  rotorstudio::ui::SensitivityPanel* view = window.explorePanel()->sensitivityPanel();
  QEventLoop loop;
  bool ended = false;
  QObject::connect(view, &rotorstudio::ui::SensitivityPanel::finished, &loop, [&] {
    ended = true;
    loop.quit();
  });
  QObject::connect(view, &rotorstudio::ui::SensitivityPanel::failed, &loop, &QEventLoop::quit);
  QTimer::singleShot(kDemoTimeoutMs, &loop, &QEventLoop::quit);
  if (!window.explorePanel()->computeSensitivities()) {
    *error = window.explorePanel()->message();
    return false;
  }
  loop.exec();
  if (!ended)
    *error = view->message();
  return ended;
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
  waitForFanPlot(window);  // of the best design, computed after the run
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
                     "quasi-steady aerodynamics, population 4, 2 generations), then evaluate its "
                     "best design as --explore-best does."));
  const QCommandLineOption tab(
      QStringLiteral("tab"),
      QStringLiteral("With --screenshot: show the tab NAME (plots, rotor, ...) in front."),
      QStringLiteral("NAME"));
  const QCommandLineOption explore_best(
      QStringLiteral("explore-best"),
      QStringLiteral("With --screenshot: evaluate the best design of the run shown (the demo's, "
                     "or the session's newest run) against its baseline in the Explore tab, "
                     "and wait for it."));
  const QCommandLineOption sweep(
      QStringLiteral("sweep"),
      QStringLiteral("With --screenshot: run the Sweep tab's sweep (its default range of the "
                     "advance ratio, the baseline and the best design of the run shown) and wait "
                     "for it."));
  const QCommandLineOption explore_inflow(
      QStringLiteral("explore-inflow"),
      QStringLiteral("With --screenshot: the inflow of the Explore tab's evaluation, KEY uniform, "
                     "linear or free_wake (default: the run's own)."),
      QStringLiteral("KEY"));
  const QCommandLineOption explore_view(
      QStringLiteral("explore-view"),
      QStringLiteral("With --screenshot: bring the Explore tab's view whose name contains NAME "
                     "(loads, airloads, vortices, sensitivities) to the front; the "
                     "sensitivities' view computes the hand design's first."),
      QStringLiteral("NAME"));
  parser.addOption(screenshot);
  parser.addOption(explore_inflow);
  parser.addOption(explore_view);
  parser.addOption(run_demo);
  parser.addOption(explore_best);
  parser.addOption(sweep);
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
  if ((parser.isSet(run_demo) || parser.isSet(explore_best) || parser.isSet(explore_inflow) ||
       parser.isSet(explore_view) || parser.isSet(sweep) || parser.isSet(tab)) &&
      !parser.isSet(screenshot)) {
    std::fprintf(stderr,
                 "rotorstudio: --run-demo, --explore-best, --explore-inflow, --explore-view, "
                 "--sweep and --tab go with --screenshot FILE\n");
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
    window.show();
    if (parser.isSet(run_demo) && !runDemo(window)) {
      std::fprintf(stderr, "rotorstudio: the demo run did not finish: %s\n",
                   qPrintable(window.message()));
      return 1;
    }
    waitForFanPlot(window);  // a session's run shown, or the baseline's
    // The demo's screenshots show every tab's content: the Explore tab's comparison too.
    const bool explore = parser.isSet(explore_best) || parser.isSet(run_demo);
    if (parser.isSet(explore_inflow)) {
      QComboBox* inflow = window.explorePanel()->inflowBox();
      const int index =
          inflow->findData(parser.value(explore_inflow), rotorstudio::ui::kChoiceKeyRole);
      if (index < 0) {
        std::fprintf(stderr, "rotorstudio: --explore-inflow: no inflow \"%s\"\n",
                     qPrintable(parser.value(explore_inflow)));
        return 2;
      }
      inflow->setCurrentIndex(index);
    }
    if (QString error; explore && !exploreBest(window, &error)) {
      std::fprintf(stderr, "rotorstudio: --explore-best: %s\n", qPrintable(error));
      return 1;
    }
    if (parser.isSet(explore_view)) {
      QTabWidget* views = window.explorePanel()->views();
      int found = -1;
      for (int i = 0; i < views->count() && found < 0; ++i) {
        if (views->tabText(i).contains(parser.value(explore_view), Qt::CaseInsensitive))
          found = i;
      }
      if (found < 0) {
        std::fprintf(stderr, "rotorstudio: --explore-view: no view named \"%s\"\n",
                     qPrintable(parser.value(explore_view)));
        return 2;
      }
      views->setCurrentIndex(found);
      QString error;
      if (views->widget(found) == window.explorePanel()->sensitivityPanel() &&
          !computeSensitivities(window, &error)) {
        std::fprintf(stderr, "rotorstudio: --explore-view: %s\n", qPrintable(error));
        return 1;
      }
    }
    if (QString error; parser.isSet(sweep) && !runSweep(window, &error)) {
      std::fprintf(stderr, "rotorstudio: --sweep: %s\n", qPrintable(error));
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
