// A session another process writes, open in the window: a writer on its own thread and its own
// connection (as the CLI's `optimize --db` writes, one transaction per generation) records a run
// generation by generation while the window has the session open. The window's runs list and
// plots gain every generation, the end is reported (completed; interrupted when the writer's
// process is gone), and the window stops reading the file once no run is live.
#include <QLabel>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <limits>
#include <string>
#include <thread>

#include "rotorstudio/database/run_owner.hpp"
#include "rotorstudio/database/session.hpp"
#include "rotorstudio/database/statement.hpp"
#include "rotorstudio/ui/convergence_plot.hpp"
#include "rotorstudio/ui/design_plot.hpp"
#include "rotorstudio/ui/main_window.hpp"
#include "rotorstudio/ui/recent_files.hpp"
#include "rotorstudio/ui/reduction_plot.hpp"
#include "rotorstudio/ui/runs_list.hpp"
#include "short_study.hpp"

using rotorstudio::database::Session;
using rotorstudio::ui::MainWindow;

namespace {

constexpr int kGenerations = 2;
constexpr int kSeenWithinMs = 10'000;  // the window polls every second
constexpr char kModelKey[] = "key";

// A design result near the baseline, its normalized 4/rev loads `scale` times the baseline's.
rotorstudio::study::DesignResult result(const rotorstudio::study::StudySpec& spec, double scale) {
  rotorstudio::study::DesignResult r;
  r.design = spec.baseline();
  r.design.EIy *= 1.0 + 0.1 * (1.0 - scale);
  r.converged = true;
  r.normalized = {0.1 * scale, 0.2 * scale, 0.3 * scale, 0.4 * scale, 0.5 * scale, 0.6 * scale};
  return r;
}

rotorstudio::study::StudyProgress generation(const rotorstudio::study::StudySpec& spec, int g) {
  rotorstudio::study::StudyProgress p;
  p.generation = g;
  p.best_objective = 0.9 - 0.1 * g;
  p.mean_objective = 1.2 - 0.1 * g;
  p.worst_objective = 1.5;
  p.best = result(spec, 0.9 - 0.1 * g);
  p.reduction_percent = {10.0 + 10 * g, 10.0 + 10 * g, 10.0 + 10 * g,
                         10.0 + 10 * g, 10.0 + 10 * g, 10.0 + 10 * g};
  p.evaluations = static_cast<std::size_t>(4 * (g + 1));
  p.computed = p.evaluations;
  p.wall_s = 1.0 + g;
  p.report.generation = g;
  p.report.best_genome = {0.5, 0.5};
  p.report.population = {{0.5, 0.5}};
  p.report.fitness = {p.best_objective};
  p.batch = {p.best};
  return p;
}

// How the writer ends its run.
enum class Ending { Finished, ProcessGone };

// Writes run 1 of the session at `path`: generation g once `allowed` >= g (`written` says the
// last written), then its end once `allowed` > kGenerations.
void writeRun(const std::string& path, Ending ending, const std::atomic<int>& allowed,
              std::atomic<int>& written) {
  const auto spec = rotorstudio::ui::testing::shortStudy(4, kGenerations);
  Session session = Session::create(path, spec);
  const long long run = session.beginRun(spec, kModelKey);
  session.storeEvaluation(kModelKey, result(spec, 1.0));  // the baseline's loads
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  const auto waitFor = [&](int step) {
    while (allowed.load() < step && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
  };
  for (int g = 0; g <= kGenerations; ++g) {
    waitFor(g);
    session.recordGeneration(run, generation(spec, g));
    written = g;
  }
  waitFor(kGenerations + 1);
  if (ending == Ending::Finished) {
    rotorstudio::study::StudyResult r;
    r.ga.status = rotorstudio::optim::GaStatus::Completed;
    r.baseline = result(spec, 1.0);
    r.baseline_objective = 1.0;
    r.best = generation(spec, kGenerations).best;
    r.best_objective = generation(spec, kGenerations).best_objective;
    session.finishRun(run, r);
  } else {  // the owner's process as if it had started at another time: gone
    rotorstudio::database::RunOwner gone = rotorstudio::database::RunOwner::self();
    gone.start_ticks += 1;
    rotorstudio::database::Statement(session.connection(), "UPDATE runs SET owner = ? WHERE id = ?")
        .bind(1, gone.text())
        .bind(2, run)
        .run();
  }
  written = kGenerations + 1;
}

// A writer of run 1 of a session `name` in a folder of its own, on its own thread (writeRun):
// generation g is written once allow(g) was called, the end after allow(kGenerations + 1) (or on
// destruction, which waits for the thread).
class Writer {
 public:
  Writer(const QString& name, Ending ending)
      : path_(dir_.filePath(name)),
        thread_(writeRun, path_.toStdString(), ending, std::cref(allowed_), std::ref(written_)) {}
  ~Writer() {
    allowed_ = kGenerations + 1;
    thread_.join();
  }
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  const QString& path() const { return path_; }
  void allow(int step) { allowed_ = step; }
  // Whether generation `g` is written within `timeout_ms` (events are processed meanwhile).
  bool wrote(int g, int timeout_ms) const {
    return QTest::qWaitFor([this, g] { return written_.load() >= g; }, timeout_ms);
  }

 private:
  QTemporaryDir dir_;
  QString path_;
  std::atomic<int> allowed_{0}, written_{-1};
  std::thread thread_;
};

// Whether a label of the status bar shows `text` exactly.
bool statusShows(MainWindow& window, const QString& text) {
  const QList<QLabel*> labels = window.statusBar()->findChildren<QLabel*>();
  return std::any_of(labels.begin(), labels.end(),
                     [&text](const QLabel* label) { return label->text() == text; });
}

QString liveGeneration(int g) {
  return QStringLiteral("Generation %1/%2 (written by another process)").arg(g).arg(kGenerations);
}

QString runText(const MainWindow& window) {
  return window.runsList()->count() == 1 ? window.runsList()->item(0)->text() : QString();
}

}  // namespace

class TestLiveSession : public QObject {
  Q_OBJECT

 private slots:
  void init() { rotorstudio::ui::RecentFiles().clear(); }

  void aRunAnotherProcessWritesIsShownLiveToItsEnd() {
    Writer writer(QStringLiteral("live.rotorstudy"), Ending::Finished);
    QVERIFY(writer.wrote(0, kSeenWithinMs));
    MainWindow window;
    window.show();
    QVERIFY2(window.openSession(writer.path()), qPrintable(window.message()));
    QVERIFY2(window.message().contains(QStringLiteral("being written by another process")),
             qPrintable(window.message()));
    QVERIFY(window.followsLiveRun());
    QVERIFY2(runText(window).contains(QStringLiteral("running, gen. 0/2")),
             qPrintable(runText(window)));
    QCOMPARE(window.convergencePlot()->points().size(), std::size_t{1});
    QVERIFY(statusShows(window, liveGeneration(0)));
    for (int g = 1; g <= kGenerations; ++g) {
      writer.allow(g);
      QTRY_COMPARE_WITH_TIMEOUT(window.convergencePlot()->points().size(),
                                static_cast<std::size_t>(g + 1), kSeenWithinMs);
      QCOMPARE(window.convergencePlot()->points().back().best, 0.9 - 0.1 * g);
      QCOMPARE(window.designPlot()->points().size(), static_cast<std::size_t>(g + 1));
      QTRY_VERIFY2_WITH_TIMEOUT(
          runText(window).contains(QStringLiteral("running, gen. %1/2").arg(g)),
          qPrintable(runText(window)), kSeenWithinMs);
      QVERIFY(window.reductionPlot()->reductions().has_value());
      QVERIFY(statusShows(window, liveGeneration(g)));
      QVERIFY(window.followsLiveRun());
    }
    writer.allow(kGenerations + 1);
    QTRY_VERIFY2_WITH_TIMEOUT(runText(window).contains(QStringLiteral("completed, gen. 2/2")),
                              qPrintable(runText(window)), kSeenWithinMs);
    QVERIFY2(window.message().contains(QStringLiteral("Run 1 has ended: completed")),
             qPrintable(window.message()));
    QVERIFY(!statusShows(window, liveGeneration(kGenerations)));
    QVERIFY(!window.followsLiveRun());  // nothing live: no more reading
  }

  void aRunWhoseWriterIsGoneIsReportedInterrupted() {
    Writer writer(QStringLiteral("gone.rotorstudy"), Ending::ProcessGone);
    QVERIFY(writer.wrote(0, kSeenWithinMs));
    MainWindow window;
    QVERIFY(window.openSession(writer.path()) && window.followsLiveRun());
    writer.allow(kGenerations + 1);
    QTRY_VERIFY2_WITH_TIMEOUT(runText(window).contains(QStringLiteral("interrupted")),
                              qPrintable(runText(window)), kSeenWithinMs);
    QVERIFY2(window.message().contains(QStringLiteral("Run 1 has ended: interrupted")),
             qPrintable(window.message()));
    QCOMPARE(window.convergencePlot()->points().size(), std::size_t{kGenerations + 1});
    QVERIFY(!window.followsLiveRun());
  }

  void aSessionWithNoLiveRunIsNotPolled() {
    Writer writer(QStringLiteral("done.rotorstudy"), Ending::Finished);
    writer.allow(kGenerations + 1);
    QVERIFY(writer.wrote(kGenerations + 1, kSeenWithinMs));  // its end too
    MainWindow window;
    QVERIFY2(window.openSession(writer.path()), qPrintable(window.message()));
    QVERIFY(!window.followsLiveRun());
  }
};

QTEST_MAIN(TestLiveSession)
#include "test_live_session.moc"
