#include "rotorstudio/ui/main_window.hpp"

#include <qwt_text.h>

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QSplitter>
#include <QStatusBar>
#include <QTabWidget>
#include <QTimer>
#include <QUndoStack>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <exception>
#include <filesystem>

#include "rotorstudio/database/session.hpp"
#include "rotorstudio/resources.hpp"
#include "rotorstudio/study/study_file.hpp"
#include "rotorstudio/ui/azimuth_plot.hpp"
#include "rotorstudio/ui/convergence_plot.hpp"
#include "rotorstudio/ui/design_plot.hpp"
#include "rotorstudio/ui/explore_panel.hpp"
#include "rotorstudio/ui/fan_plot.hpp"
#include "rotorstudio/ui/front_plot.hpp"
#include "rotorstudio/ui/memory_run.hpp"
#include "rotorstudio/ui/plot_refresher.hpp"
#include "rotorstudio/ui/progress_text.hpp"
#include "rotorstudio/ui/recent_files.hpp"
#include "rotorstudio/ui/reduction_plot.hpp"
#include "rotorstudio/ui/rotor_document.hpp"
#include "rotorstudio/ui/rotor_panel.hpp"
#include "rotorstudio/ui/run_controller.hpp"
#include "rotorstudio/ui/runs_change.hpp"
#include "rotorstudio/ui/runs_list.hpp"
#include "rotorstudio/ui/settings_panel.hpp"
#include "rotorstudio/ui/standard_shortcut.hpp"
#include "rotorstudio/ui/sweep_panel.hpp"
#include "rotorstudio/version.hpp"

namespace rotorstudio::ui {

namespace {

// How often a session another process writes is read again (a run's generations take seconds).
constexpr int kLivePollMs = 1000;

// The study a new window starts from: the paper's case II (min-max, linear inflow).
study::StudySpec defaultStudy() {
  return study::presetStudy(2, resources::find);
}

std::vector<ConvergencePoint> historyOf(const std::vector<database::GenerationRecord>& records) {
  std::vector<ConvergencePoint> points;
  for (const database::GenerationRecord& g : records)
    points.push_back({g.generation, g.best, g.mean});
  return points;
}

std::array<double, 4> designOf(const std::vector<double>& values) {
  std::array<double, 4> design{};
  std::copy_n(values.begin(), std::min<std::size_t>(values.size(), 4), design.begin());
  return design;
}

// Whether a generation's best converged (a failed best, J infinite, has no design to show).
bool hasBestDesign(const database::GenerationRecord& g) {
  return g.best_design.size() == 4 && std::isfinite(g.best);
}

std::vector<DesignPoint> designHistoryOf(const std::vector<database::GenerationRecord>& records,
                                         const model::DesignVector& baseline) {
  std::vector<DesignPoint> points;
  for (const database::GenerationRecord& g : records) {
    if (hasBestDesign(g))
      points.push_back(designPoint(g.generation, designOf(g.best_design), baseline.asArray()));
  }
  return points;
}

}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setObjectName(QStringLiteral("mainWindow"));
  controller_ = new RunController(this);
  refresher_ = new PlotRefresher(this);
  recent_ = new RecentFiles(this);
  live_timer_ = new QTimer(this);
  live_timer_->setInterval(kLivePollMs);
  connect(live_timer_, &QTimer::timeout, this, &MainWindow::pollSession);
  const study::StudySpec study = defaultStudy();
  rotor_ = new RotorDocument(study.rotor, this);

  auto* splitter = new QSplitter(Qt::Horizontal, this);
  splitter->addWidget(buildControls(study));
  tabs_ = new QTabWidget(splitter);
  tabs_->setObjectName(QStringLiteral("mainTabs"));
  tabs_->addTab(buildPlots(), tr("&Plots"));
  rotor_panel_ = new RotorPanel(rotor_, tabs_);
  tabs_->addTab(rotor_panel_, tr("R&otor"));
  explore_ = new ExplorePanel([this](QString* error) { return currentStudy(error); }, tabs_);
  tabs_->addTab(explore_, tr("E&xplore"));  // Alt+E is the Edit menu
  sweep_ = new SweepPanel([this](QString* error) { return currentStudy(error); },
                          [this] { return explore_->handDesign(); }, tabs_);
  tabs_->addTab(sweep_, tr("&Sweep"));
  splitter->addWidget(tabs_);
  splitter->setStretchFactor(0, 0);
  splitter->setStretchFactor(1, 1);
  splitter->setChildrenCollapsible(false);
  setCentralWidget(splitter);
  buildMenus();

  generation_label_ = new QLabel(this);
  rate_label_ = new QLabel(this);
  remaining_label_ = new QLabel(this);
  for (QLabel* label : {generation_label_, rate_label_, remaining_label_}) {
    label->setContentsMargins(10, 0, 10, 0);
    statusBar()->addPermanentWidget(label);
  }

  connect(controller_, &RunController::runStarted, this, &MainWindow::onRunStarted);
  connect(controller_, &RunController::generationCompleted, this, &MainWindow::onGeneration);
  connect(controller_, &RunController::failed, this, &MainWindow::onRunFailed);
  connect(controller_, &RunController::finished, this, &MainWindow::onRunFinished);
  connect(runs_list_, &RunsList::runSelected, this, &MainWindow::showStoredRun);
  connect(runs_list_, &QListWidget::itemSelectionChanged, this, &MainWindow::updateResume);
  connect(resume_button_, &QPushButton::clicked, this,
          [this] { resumeRun(runs_list_->selectedRun()); });
  connect(settings_, &SettingsPanel::validityChanged, this,
          [this](bool) { setRunning(controller_->isRunning()); });
  connect(run_button_, &QPushButton::clicked, this, &MainWindow::startRun);
  connect(stop_button_, &QPushButton::clicked, this, &MainWindow::stopRun);
  connect(rotor_, &RotorDocument::changed, this, [this] {
    settings_->setRotor(rotor_->rotor());
    showBaselineFan();
  });
  showBaselineFan();
  // A new rotor: the bounds follow its baseline (the paper's move limits).
  connect(rotor_panel_, &RotorPanel::imported, this, [this](const QString& path) {
    settings_->usePaperBounds(true);
    showMessage(
        tr("Imported %1: the design bounds are now +-30 % / +-20 % of its baseline.").arg(path));
  });
  // Errors of the other tabs reach the message area and the status bar, beside every tab.
  connect(rotor_panel_, &RotorPanel::fileFailed, this, &MainWindow::reportError);
  connect(explore_, &ExplorePanel::errorShown, this,
          [this](const QString& text) { showMessage(text, true); });
  connect(sweep_, &SweepPanel::errorShown, this,
          [this](const QString& text) { showMessage(text, true); });
  connect(sweep_, &SweepPanel::started, this, [this] { sweep_session_ = session_path_; });
  connect(sweep_, &SweepPanel::computed, this, [this](const database::SweepRecord& sweep) {
    if (sweep_session_ != session_path_) {
      sweep_->showMessage(
          sweep_->message() + tr(". Not stored: another session was opened while it ran."), false);
      return;
    }
    storeSweep(sweep);
  });
  connect(rotor_->undoStack(), &QUndoStack::cleanChanged, this,
          [this](bool clean) { setWindowModified(!clean); });

  setRunning(false);
  updateTitle();
  showMessage(
      tr("Ready: baseline BO-105-like rotor, case II study (runs are kept in memory "
         "until a session is opened or created)"));
  resize(1440, 900);
}

MainWindow::~MainWindow() {
  controller_->stopAndWait();
}

QWidget* MainWindow::buildControls(const study::StudySpec& study) {
  auto* panel = new QWidget;
  auto* layout = new QVBoxLayout(panel);
  settings_ = new SettingsPanel(study, panel);
  layout->addWidget(settings_);

  auto* buttons = new QHBoxLayout;
  run_button_ = new QPushButton(tr("Run"), panel);
  run_button_->setObjectName(QStringLiteral("runButton"));
  run_button_->setDefault(true);
  stop_button_ = new QPushButton(tr("Stop"), panel);
  stop_button_->setObjectName(QStringLiteral("stopButton"));
  buttons->addWidget(run_button_);
  buttons->addWidget(stop_button_);
  layout->addLayout(buttons);

  message_ = new QLabel(panel);
  message_->setObjectName(QStringLiteral("messageLabel"));
  message_->setWordWrap(true);
  message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(message_);

  auto* runs = new QGroupBox(tr("Runs of the session"), panel);
  auto* runs_layout = new QVBoxLayout(runs);
  runs_list_ = new RunsList(runs);
  runs_layout->addWidget(runs_list_);
  resume_button_ = new QPushButton(tr("Resume the selected run"), runs);
  resume_button_->setObjectName(QStringLiteral("resumeButton"));
  resume_button_->setToolTip(
      tr("Continue a run that did not finish (stopped, interrupted, failed): its stored "
         "generations replay from the session's evaluations, then it goes on"));
  runs_layout->addWidget(resume_button_);
  layout->addWidget(runs, 1);

  auto* scroll = new QScrollArea;
  scroll->setWidget(panel);
  scroll->setWidgetResizable(true);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  scroll->setMinimumWidth(panel->sizeHint().width() + 24);
  return scroll;
}

QWidget* MainWindow::buildPlots() {
  auto* area = new QWidget;
  auto* grid = new QGridLayout(area);
  convergence_plot_ = new ConvergencePlot(area);
  reduction_plot_ = new ReductionPlot(area);
  design_plot_ = new DesignPlot(area);
  fan_plot_ = new FanPlot(area);
  tip_plot_ = makeTipResponsePlot(area);
  hub_plot_ = makeHubLoadPlot(area);
  grid->addWidget(convergence_plot_, 0, 0);
  grid->addWidget(reduction_plot_, 0, 1);
  grid->addWidget(design_plot_, 1, 0);
  grid->addWidget(fan_plot_, 1, 1);
  grid->addWidget(tip_plot_, 2, 0);
  grid->addWidget(hub_plot_, 2, 1);
  for (int row = 0; row < 3; ++row)  // equal rows, whatever each plot's size hint
    grid->setRowStretch(row, 1);
  front_plot_ = new FrontPlot(area);
  front_plot_->hide();
  grid->addWidget(front_plot_, 3, 0, 1, 2);
  for (LivePlot* plot : runPlots()) {
    refresher_->add(plot);
    connect(plot, &LivePlot::exported, this, [this](const QString& text) { showMessage(text); });
  }
  connect(front_plot_, &FrontPlot::designChosen, this, [this](const model::DesignVector& x) {
    explore_->setHandDesign(x);
    tabs_->setCurrentWidget(explore_);
    showMessage(tr("A design of the front is in Explore: press Evaluate to compare it"));
  });
  setEmptyText(tr("No run yet: press Run"));
  return area;
}

std::array<LivePlot*, 7> MainWindow::runPlots() const {
  return {convergence_plot_, reduction_plot_, design_plot_, fan_plot_,
          tip_plot_,         hub_plot_,       front_plot_};
}

void MainWindow::prepareFrontPlot(const study::StudySpec& study) {
  const bool pareto = study.objective.kind == study::ObjectiveKind::Pareto;
  front_plot_->clear();
  if (pareto)
    front_plot_->setObjectives(study.objective);
  front_plot_->setVisible(pareto);
  if (auto* grid = qobject_cast<QGridLayout*>(front_plot_->parentWidget()->layout()))
    grid->setRowStretch(3, pareto ? 1 : 0);
}

void MainWindow::setEmptyText(const QString& text) {
  for (LivePlot* plot : runPlots())
    plot->setEmptyText(text);
}

void MainWindow::setPlotsSubject(const QString& study_name, long long run_id) {
  const QString run = run_id != 0 ? tr("run %1").arg(run_id) : tr("run in memory");
  for (LivePlot* plot : runPlots()) {
    if (plot != fan_plot_ && plot != front_plot_)  // its title names its design
      plot->setSubject(tr("%1; %2, best design").arg(study_name, run));
  }
  fan_plot_->setSubject(tr("%1; %2").arg(study_name, run));
  front_plot_->setSubject(tr("%1; %2").arg(study_name, run));
}

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->setObjectName(QStringLiteral("fileMenu"));
  file->addAction(tr("&New session..."), this, &MainWindow::newSessionDialog)
      ->setShortcut(QKeySequence::New);
  file->addAction(tr("&Open session..."), this, &MainWindow::openSessionDialog)
      ->setShortcut(QKeySequence::Open);
  recent_menu_ = file->addMenu(tr("Open &recent"));
  recent_menu_->setObjectName(QStringLiteral("recentMenu"));
  connect(recent_menu_, &QMenu::aboutToShow, this, &MainWindow::fillRecentMenu);
  connect(recent_, &RecentFiles::changed, this, &MainWindow::fillRecentMenu);
  fillRecentMenu();
  file->addAction(tr("Save session &as..."), this, &MainWindow::saveSessionAsDialog)
      ->setShortcuts(standardShortcut(QKeySequence::SaveAs, QKeySequence(tr("Ctrl+Shift+S"))));
  file->addSeparator();
  file->addAction(tr("&Import rotor..."), rotor_panel_, &RotorPanel::importDialog);
  // The session is written as a run goes: what Save keeps is the rotor's edits (the title's *).
  file->addAction(tr("&Export rotor..."), rotor_panel_, &RotorPanel::exportDialog)
      ->setShortcut(QKeySequence::Save);
  file->addSeparator();
  file->addAction(tr("&Quit"), this, &QWidget::close)
      ->setShortcuts(standardShortcut(QKeySequence::Quit, QKeySequence(tr("Ctrl+Q"))));
  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  QUndoStack* stack = rotor_->undoStack();
  undo_ = edit->addAction(tr("&Undo"), stack, &QUndoStack::undo);
  undo_->setShortcut(QKeySequence::Undo);
  redo_ = edit->addAction(tr("&Redo"), stack, &QUndoStack::redo);
  redo_->setShortcut(QKeySequence::Redo);
  for (auto changed : {&QUndoStack::canUndoChanged, &QUndoStack::canRedoChanged})
    connect(stack, changed, this, &MainWindow::updateUndoActions);
  for (auto changed : {&QUndoStack::undoTextChanged, &QUndoStack::redoTextChanged})
    connect(stack, changed, this, &MainWindow::updateUndoActions);
  QMenu* run = menuBar()->addMenu(tr("&Run"));
  run->addAction(tr("&Run"), this, &MainWindow::startRun);
  run->addAction(tr("&Stop"), this, &MainWindow::stopRun);
}

void MainWindow::showMessage(const QString& text, bool error) {
  message_->setText(text);
  message_->setStyleSheet(error ? QStringLiteral("color: #b00020;") : QString());
  statusBar()->showMessage(text);
}

void MainWindow::reportError(const QString& title, const QString& text) {
  showMessage(text, true);
  auto* box = new QMessageBox(QMessageBox::Warning, title, text, QMessageBox::Ok, this);
  box->setObjectName(QStringLiteral("errorBox"));
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();  // window-modal, and returns at once (a run's signals keep coming)
}

bool MainWindow::showTab(const QString& title) {
  for (int i = 0; i < tabs_->count(); ++i) {
    if (tabs_->tabText(i).remove(QLatin1Char('&')).compare(title, Qt::CaseInsensitive) == 0) {
      tabs_->setCurrentIndex(i);
      return true;
    }
  }
  return false;
}

bool MainWindow::followsLiveRun() const {
  return live_timer_->isActive();
}

QString MainWindow::message() const {
  return message_->text();
}

void MainWindow::setRunning(bool running) {
  run_button_->setEnabled(!running && settings_->problem().isEmpty());
  stop_button_->setEnabled(running);
  updateResume();
  settings_->setEditable(!running);
  rotor_panel_->setEditable(!running);
  updateUndoActions();
  runs_list_->setEnabled(!running);
}

void MainWindow::updateUndoActions() {
  const QUndoStack* stack = rotor_->undoStack();
  const bool editable = !controller_->isRunning();
  undo_->setEnabled(editable && stack->canUndo());
  redo_->setEnabled(editable && stack->canRedo());
  undo_->setText(stack->canUndo() ? tr("&Undo %1").arg(stack->undoText()) : tr("&Undo"));
  redo_->setText(stack->canRedo() ? tr("&Redo %1").arg(stack->redoText()) : tr("&Redo"));
}

void MainWindow::updateTitle() {
  QString title = QStringLiteral("RotorStudio %1").arg(QString::fromLatin1(rotorstudio::kVersion));
  if (!session_path_.isEmpty())
    title += QStringLiteral(" - ") + QFileInfo(session_path_).fileName();
  setWindowTitle(title + QStringLiteral("[*]"));
}

study::StudySpec MainWindow::attachSession(const QString& path, bool keep_plots) {
  auto session = std::make_unique<database::Session>(
      database::Session::open(std::filesystem::path(path.toStdString()), true));
  const std::vector<database::RunRecord> runs = session->runs();
  study::StudySpec study = runs.empty() ? session->study() : session->runStudy(runs.back().id);
  session_ = std::move(session);
  session_path_ = path;
  recent_->add(path);
  run_in_memory_ = false;  // saved into this file, or its plots are cleared: nothing to lose
  memory_runs_.clear();
  if (!keep_plots) {
    reductions_.clear();
    clearPlots();
    pending_sweep_.reset();  // computed for another file
    showStoredSweep();
  }
  refreshRuns();
  updateTitle();
  return study;
}

bool MainWindow::openSession(const QString& path) {
  if (controller_->isRunning()) {
    showMessage(tr("Stop the run before opening another session."), true);
    return false;
  }
  try {
    showStudy(attachSession(path));
  } catch (const std::exception& e) {
    recent_->remove(path);
    showMessage(tr("Could not open the session: %1").arg(QString::fromStdString(e.what())), true);
    return false;
  }
  const long long last =
      runs_list_->count() > 0
          ? runs_list_->item(runs_list_->count() - 1)->data(Qt::UserRole).toLongLong()
          : 0;
  QString opened = tr("Opened %1: %n run(s)", nullptr, runs_list_->count()).arg(path);
  if (session_) {
    QStringList interrupted;
    for (const database::RunRecord& run : session_->runs()) {
      if (run.status == "interrupted")
        interrupted << QString::number(run.id);
    }
    if (!interrupted.isEmpty())
      opened += tr("; interrupted (their process ended before finishing them), to resume: run %1")
                    .arg(interrupted.join(QStringLiteral(", ")));
    QStringList live;
    for (const database::RunRecord& run : seen_runs_) {
      if (run.status == "running")
        live << QString::number(run.id);
    }
    if (!live.isEmpty())
      opened += tr("; being written by another process, shown as its generations come: run %1")
                    .arg(live.join(QStringLiteral(", ")));
  }
  showMessage(opened);
  runs_list_->selectRun(last);
  showLiveGeneration();
  return true;
}

bool MainWindow::saveSessionAs(const QString& path) {
  if (controller_->isRunning()) {
    showMessage(tr("Stop the run before saving the session under another name."), true);
    return false;
  }
  const std::size_t saved_runs = memory_runs_.size();
  long long shown = 0;  // the run in memory shown, as saved
  try {
    const std::filesystem::path target = path.toStdString();
    if (session_) {
      session_->backupTo(target);
    } else {
      QString error;
      const std::optional<study::StudySpec> spec = currentStudy(&error);
      if (!spec)
        throw std::runtime_error(error.toStdString());
      saveMemoryRuns(target, *spec, &shown);
    }
    attachSession(path, true);
  } catch (const std::exception& e) {
    showMessage(tr("Could not save the session: %1").arg(QString::fromStdString(e.what())), true);
    return false;
  }
  storePendingSweep();
  if (shown != 0) {  // the same plots, now read from the file, under the run's id there
    {
      const QSignalBlocker quiet(runs_list_);
      runs_list_->selectRun(shown);
    }
    showStoredRun(shown);
    updateResume();
  }
  showMessage(saved_runs == 0
                  ? tr("Saved the session as %1: new runs go there.").arg(path)
                  : tr("Saved the session as %1 with the %n run(s) kept in memory: new runs go "
                       "there.",
                       nullptr, static_cast<int>(saved_runs))
                        .arg(path));
  return true;
}

void MainWindow::saveMemoryRuns(const std::filesystem::path& target, const study::StudySpec& study,
                                long long* shown) {
  // Session::create writes the file whole under a temporary name first (and refuses a file that
  // exists); the runs go in after it, each generation in its own transaction as a run writes it.
  std::exception_ptr error;
  {
    database::Session session = database::Session::create(target, study);
    try {
      for (const std::shared_ptr<const MemoryRun>& run : memory_runs_)
        *shown = run->saveInto(session);
    } catch (...) {
      error = std::current_exception();
    }
    // Closed here, its WAL folded into the file; on an error the file, holding part of what was
    // shown, is not left behind.
  }
  if (error) {
    std::error_code ignored;
    for (const char* suffix : {"", "-wal", "-shm"})
      std::filesystem::remove(target.string() + suffix, ignored);
    std::rethrow_exception(error);
  }
}

void MainWindow::saveSessionAsDialog() {
  if (const QString path = askNewSessionPath(tr("Save session as")); !path.isEmpty())
    saveSessionAs(path);
}

QString MainWindow::askNewSessionPath(const QString& title) {
  QString path =
      QFileDialog::getSaveFileName(this, title, QString(), tr("Study sessions (*.rotorstudy)"));
  if (!path.isEmpty() && QFileInfo(path).suffix().isEmpty())
    path += QStringLiteral(".rotorstudy");
  return path;
}

void MainWindow::fillRecentMenu() {
  recent_menu_->clear();
  const QStringList files = recent_->files();
  for (const QString& path : files) {
    QAction* open = recent_menu_->addAction(QFileInfo(path).fileName(), this,
                                            [this, path] { openSessionAsked(path); });
    open->setToolTip(path);
    open->setData(path);
  }
  if (files.isEmpty())
    recent_menu_->addAction(tr("(none)"))->setEnabled(false);
  else
    recent_menu_->addAction(tr("Clear the list"), recent_, &RecentFiles::clear);
}

bool MainWindow::newSession(const QString& path) {
  if (controller_->isRunning()) {
    showMessage(tr("Stop the run before starting another session."), true);
    return false;
  }
  if (QFileInfo::exists(path)) {
    showMessage(tr("%1 exists already: open it, or choose a new file name.").arg(path), true);
    return false;
  }
  if (!session_ && !memory_runs_.empty())  // the runs kept in memory go into the new file
    return saveSessionAs(path);
  session_.reset();
  seen_runs_.clear();
  live_timer_->stop();
  session_path_ = path;
  recent_->add(path);
  reductions_.clear();
  run_in_memory_ = false;  // as in attachSession
  memory_runs_.clear();
  runs_list_->clear();
  clearPlots();
  updateTitle();
  showMessage(tr("New session %1: it is written by the first run.").arg(path));
  return true;
}

void MainWindow::openSessionDialog() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Open session"), QString(),
                                                    tr("Study sessions (*.rotorstudy)"));
  if (!path.isEmpty())
    openSessionAsked(path);
}

void MainWindow::openSessionAsked(const QString& path) {
  // While a run goes openSession refuses, saying why: nothing to ask.
  if (controller_->isRunning() || confirmRunInMemory(tr("opening a session")))
    openSession(path);
}

void MainWindow::newSessionDialog() {
  if (const QString path = askNewSessionPath(tr("New session")); !path.isEmpty())
    newSession(path);
}

bool MainWindow::startRun() {
  if (controller_->isRunning()) {
    showMessage(tr("A run is going: stop it first."), true);
    return false;
  }
  QString error;
  const std::optional<study::StudySpec> spec = currentStudy(&error);
  if (!spec) {
    showMessage(tr("Settings refused: %1").arg(error), true);
    return false;
  }
  clearPlots();
  live_run_ = 0;
  runs_before_ = runs_list_->count();
  run_in_memory_ = session_path_.isEmpty();
  shown_study_ = QString::fromStdString(spec->name);
  setPlotsSubject(shown_study_, 0);
  prepareFrontPlot(*spec);
  controller_->start(*spec, session_path_);
  setRunning(true);
  showProgress(startingText());
  setEmptyText(tr("Waiting for the first generation\u2026"));
  showMessage(
      tr("Running: population %1, %2 generations%3")
          .arg(spec->ga.population)
          .arg(spec->ga.generations)
          .arg(session_path_.isEmpty() ? tr(" (in memory)") : tr(" into %1").arg(session_path_)));
  return true;
}

bool MainWindow::startDemoRun() {
  study::StudySpec demo = defaultStudy();
  demo.rotor.analysis.aerodynamics = model::Aerodynamics::QuasiSteady;
  demo.ga.population = 4;
  demo.ga.generations = 2;
  demo.threads = 2;
  showStudy(demo);
  return startRun();
}

void MainWindow::showStudy(const study::StudySpec& study) {
  settings_->setStudy(study);
  rotor_->load(study.rotor);
}

bool MainWindow::resumeRun(long long run_id) {
  if (controller_->isRunning() || !session_ || run_id == 0) {
    showMessage(tr("Select a run of the open session, with no run going, to resume it."), true);
    return false;
  }
  clearPlots();
  live_run_ = run_id;
  runs_before_ = runs_list_->count();
  try {
    const study::StudySpec study = session_->runStudy(run_id);
    shown_study_ = QString::fromStdString(study.name);
    prepareFrontPlot(study);
  } catch (const std::exception&) {  // the worker reads it again, and says why it cannot
    shown_study_.clear();
  }
  setPlotsSubject(shown_study_, run_id);
  controller_->resume(session_path_, run_id);
  setRunning(true);
  showProgress(startingText());
  setEmptyText(tr("Waiting for the first generation\u2026"));
  showMessage(tr("Resuming run %1 in %2: its stored generations replay first")
                  .arg(run_id)
                  .arg(session_path_));
  return true;
}

void MainWindow::updateResume() {
  resume_button_->setEnabled(!controller_->isRunning() && session_ &&
                             runs_list_->selectedRunResumable());
}

void MainWindow::stopRun() {
  if (!controller_->isRunning())
    return;
  controller_->requestStop();
  stop_button_->setEnabled(false);
  showMessage(tr("Stopping after the evaluations in progress..."));
}

void MainWindow::clearPlots() {
  convergence_plot_->clear();
  reduction_plot_->clear();
  design_plot_->clear();
  front_plot_->clear();
  reduction_plot_->setFooter(QwtText());
  tip_plot_->clear();
  hub_plot_->clear();
  for (QLabel* label : {generation_label_, rate_label_, remaining_label_})
    label->clear();
}

void MainWindow::refreshRuns() {
  if (!session_) {
    live_timer_->stop();
    return;
  }
  try {
    seen_runs_ = session_->runs();
    runs_list_->setRuns(seen_runs_);
  } catch (const std::exception& e) {
    showMessage(tr("Could not read the runs: %1").arg(QString::fromStdString(e.what())), true);
  }
  followLiveRuns();
}

void MainWindow::followLiveRuns() {
  // A run of this window's own goes through its worker's signals; another process's is read.
  const bool others_running =
      session_ && !controller_->isRunning() &&
      std::any_of(seen_runs_.begin(), seen_runs_.end(),
                  [](const database::RunRecord& r) { return r.status == "running"; });
  if (!others_running)
    live_timer_->stop();
  else if (!live_timer_->isActive())
    live_timer_->start();
}

void MainWindow::pollSession() {
  if (!session_ || controller_->isRunning()) {
    live_timer_->stop();
    return;
  }
  std::vector<database::RunRecord> runs;
  try {
    runs = session_->runs();
  } catch (const std::exception& e) {
    live_timer_->stop();
    showMessage(tr("Could not read the runs: %1").arg(QString::fromStdString(e.what())), true);
    return;
  }
  const RunsChange change = compareRuns(seen_runs_, runs);
  seen_runs_ = runs;
  {
    const QSignalBlocker quiet(runs_list_);  // the selection stays: redrawn below if it changed
    runs_list_->setRuns(runs);
  }
  updateResume();
  const long long shown = runs_list_->selectedRun();
  const auto lists = [](const std::vector<long long>& ids, long long id) {
    return std::find(ids.begin(), ids.end(), id) != ids.end();
  };
  bool shown_ended = false;
  for (const database::RunRecord& run : change.ended)
    shown_ended = shown_ended || run.id == shown;
  if (lists(change.advanced, shown) || shown_ended)
    showStoredRun(shown);
  showLiveGeneration();
  for (const database::RunRecord& run : change.ended)
    showMessage(endedText(run), run.status == "failed" || run.status == "interrupted");
  if (!change.running)
    live_timer_->stop();
}

void MainWindow::showLiveGeneration() {
  const long long shown = runs_list_->selectedRun();
  const auto live = std::find_if(
      seen_runs_.begin(), seen_runs_.end(),
      [shown](const database::RunRecord& r) { return r.id == shown && r.status == "running"; });
  if (live != seen_runs_.end())
    generation_label_->setText(tr("Generation %1/%2 (written by another process)")
                                   .arg(std::max(live->last_generation, 0))
                                   .arg(live->generations));
  else if (generation_label_->text().endsWith(tr("(written by another process)")))
    generation_label_->clear();
}

QString MainWindow::endedText(const database::RunRecord& run) {
  const QString status = QString::fromStdString(run.status);
  QString text =
      run.last_generation >= 0
          ? tr("Run %1 has ended: %2 after generation %3")
                .arg(run.id)
                .arg(status)
                .arg(run.last_generation)
          : tr("Run %1 has ended: %2 before its first generation").arg(run.id).arg(status);
  if (run.status == "interrupted")
    text += tr(" (the process writing it is gone; it can be resumed)");
  else if (!run.failure.empty())
    text += tr(" (%1)").arg(QString::fromStdString(run.failure));
  return text;
}

void MainWindow::onRunStarted(qint64 run_id) {
  live_run_ = run_id;
  setPlotsSubject(shown_study_, run_id);
  openCreatedSession();
  refreshRuns();
}

void MainWindow::openCreatedSession() {
  if (session_ || session_path_.isEmpty() || !QFileInfo::exists(session_path_))
    return;
  try {  // the worker has just created the file
    session_ = std::make_unique<database::Session>(
        database::Session::open(std::filesystem::path(session_path_.toStdString()), true));
  } catch (const std::exception& e) {
    showMessage(QString::fromStdString(e.what()), true);
    return;
  }
  storePendingSweep();
}

void MainWindow::storeSweep(const database::SweepRecord& sweep) {
  const QString done = sweep_->message();
  if (session_path_.isEmpty() || !QFileInfo::exists(session_path_)) {
    pending_sweep_ = sweep;
    sweep_->showMessage(done + tr(". Kept in memory: it goes into the session file once there is "
                                  "one (File > Save session as..., or a run)."),
                        false);
    return;
  }
  try {
    database::Session writer =
        database::Session::open(std::filesystem::path(session_path_.toStdString()));
    const long long id = writer.storeSweep(sweep);
    pending_sweep_.reset();
    sweep_->showMessage(
        done + tr(". Stored in %1 as sweep %2.").arg(QFileInfo(session_path_).fileName()).arg(id),
        false);
  } catch (const std::exception& e) {
    sweep_->showMessage(done + tr(". Not stored: %1").arg(QString::fromStdString(e.what())), true);
  }
}

void MainWindow::storePendingSweep() {
  if (!pending_sweep_)
    return;
  sweep_->showMessage(tr("The sweep computed before the session file existed"), false);
  storeSweep(*pending_sweep_);
}

void MainWindow::showStoredSweep() {
  try {
    const std::vector<database::SweepRecord> sweeps = session_->sweeps();
    if (sweeps.empty()) {
      sweep_->clearSweep();
      return;
    }
    const database::SweepRecord& last = sweeps.back();
    sweep_->showSweep(
        last, tr("Sweep %1 of %2 (stored %3): %4")
                  .arg(last.id)
                  .arg(QFileInfo(session_path_).fileName(), QString::fromStdString(last.created_at),
                       QString::fromStdString(last.model)));
  } catch (const std::exception& e) {
    sweep_->clearSweep();
    sweep_->showMessage(tr("Could not read the sweeps: %1").arg(QString::fromStdString(e.what())),
                        true);
  }
}

void MainWindow::onGeneration(const RunSnapshot& s) {
  convergence_plot_->append({s.generation, s.best_objective, s.mean_objective});
  // Nothing converged yet: the best is a failed candidate (J infinite), with no loads to show.
  if (std::isfinite(s.best_objective)) {
    reduction_plot_->setReductions(s.reduction_percent);
    design_plot_->append(designPoint(s.generation, s.best_design, s.baseline_design));
    if (live_run_ != 0)
      reductions_[live_run_] = s.reduction_percent;
  }
  if (!s.front.empty())
    front_plot_->append({s.generation, s.front});
  tip_plot_->setResponses(s.baseline, std::isfinite(s.best_objective) ? s.best : AzimuthResponse{});
  hub_plot_->setResponses(s.baseline, std::isfinite(s.best_objective) ? s.best : AzimuthResponse{});
  showProgress(progressText(s));
  refreshRuns();  // the running run's generation count as it advances
}

void MainWindow::showProgress(const ProgressText& text) {
  generation_label_->setText(text.generation);
  rate_label_->setText(text.rate);
  remaining_label_->setText(text.remaining);
}

void MainWindow::onRunFailed(const QString& text) {
  reportError(tr("The run failed"), tr("The run failed: %1").arg(text));
}

void MainWindow::onRunFinished(const RunSummary& summary) {
  setRunning(false);
  remaining_label_->clear();
  const bool failed = summary.status == QStringLiteral("failed");
  setEmptyText(failed ? tr("The run failed: no generation to show") : tr("No generation to show"));
  // A run kept in memory that began (one whose study was refused has nothing to keep).
  if (summary.memory_run && summary.memory_run->ended())
    memory_runs_.push_back(summary.memory_run);
  if (!failed && summary.run_id == 0) {  // in memory
    const auto best = model::DesignVector::fromArray(summary.best_design);
    const QString label = tr("best of the last run");
    fan_plot_->showDesign(summary.study.rotor, best, label);
    explore_->setRunBest(0, best, summary.study);
    sweep_->setRunBest(label, best);
    rotor_panel_->setDesign(best, label);
  }
  if (!failed) {
    const QLocale c = QLocale::c();
    showMessage(tr("Run %1 after generation %2 in %3 s, best J %4")
                    .arg(summary.status)
                    .arg(summary.generations)
                    .arg(c.toString(summary.wall_s, 'f', 1))
                    .arg(c.toString(summary.best_objective, 'f', 4)));
  }
  // A failed run's summary has no id: it is the run that started (live_run_), or, when it failed
  // before its first generation, the session's newest if the run added one (the database marked
  // it failed).
  openCreatedSession();
  refreshRuns();
  long long shown = summary.run_id != 0 ? summary.run_id : live_run_;
  if (shown == 0 && failed && runs_list_->count() > runs_before_)
    shown = runs_list_->item(runs_list_->count() - 1)->data(Qt::UserRole).toLongLong();
  if (shown != 0 && session_) {
    {
      const QSignalBlocker quiet(runs_list_);  // shown once, below
      runs_list_->selectRun(shown);
    }
    showStoredRun(shown);
    updateResume();
  }
  live_run_ = 0;
}

void MainWindow::showStoredRun(qint64 run_id) {
  if (!session_ || controller_->isRunning())
    return;
  try {
    const std::vector<database::GenerationRecord> generations = session_->generations(run_id);
    const study::StudySpec study = session_->runStudy(run_id);
    shown_study_ = QString::fromStdString(study.name);
    setPlotsSubject(shown_study_, run_id);
    convergence_plot_->setHistory(historyOf(generations));
    design_plot_->setHistory(designHistoryOf(generations, study.baseline()));
    prepareFrontPlot(study);
    if (study.objective.kind == study::ObjectiveKind::Pareto) {
      std::vector<GenerationFront> fronts;
      for (const database::GenerationRecord& g : generations)
        fronts.push_back({g.generation, session_->front(run_id, g.generation)});
      front_plot_->setHistory(std::move(fronts));
    }
    const auto found = std::find_if(generations.rbegin(), generations.rend(), hasBestDesign);
    if (found != generations.rend()) {
      const auto best = model::DesignVector::fromArray(designOf(found->best_design));
      const QString label = tr("best of run %1").arg(run_id);
      fan_plot_->showDesign(study.rotor, best, label);
      explore_->setRunBest(run_id, best, study);
      sweep_->setRunBest(label, best);
      rotor_panel_->setDesign(best, label);
    } else {
      explore_->clearRunBest();
      sweep_->clearRunBest();
      rotor_panel_->setDesign(std::nullopt, QString());
    }
    AzimuthResponse baseline, best;
    for (const database::ResponseRecord& r : session_->responses(run_id)) {
      if (r.label == "baseline")
        baseline = azimuthResponse(r);
      else
        best = azimuthResponse(r);  // "best of generation N", in order: the last is the best
    }
    tip_plot_->setResponses(baseline, best);
    hub_plot_->setResponses(baseline, best);
    const auto seen = reductions_.find(run_id);
    const auto reduction =
        seen != reductions_.end() ? std::optional(seen->second) : session_->bestReduction(run_id);
    if (reduction) {
      reduction_plot_->setReductions(*reduction);
      reduction_plot_->setFooter(QwtText());
    } else {
      reduction_plot_->clear();
      // Sessions written before the baseline's loads were stored with the run.
      reduction_plot_->setFooter(tr("(the baseline's loads are not in this session file)"));
    }
  } catch (const std::exception& e) {
    showMessage(tr("Could not read run %1: %2").arg(run_id).arg(QString::fromStdString(e.what())),
                true);
  }
}

std::optional<study::StudySpec> MainWindow::currentStudy(QString* error) {
  settings_->setRotor(rotor_->rotor());
  return settings_->study(error);
}

void MainWindow::showBaselineFan() {
  const model::RotorSpec& rotor = rotor_->rotor();
  fan_plot_->showDesign(rotor, model::baselineDesign(rotor), tr("baseline of the edited rotor"));
  fan_plot_->setSubject(QString());
}

bool MainWindow::confirmUnsavedRotor() {
  if (rotor_->undoStack()->isClean())
    return true;
  const QMessageBox::StandardButton answer = QMessageBox::question(
      this, tr("Unsaved rotor edits"),
      tr("The rotor has edits that are not exported to a rotor file. A session keeps only the "
         "studies of its runs. Export the rotor before closing?"),
      QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
  if (answer == QMessageBox::Discard)
    return true;
  if (answer == QMessageBox::Save) {
    rotor_panel_->exportDialog();
    return rotor_->undoStack()->isClean();  // exported (a cancelled dialog keeps the window)
  }
  return false;
}

bool MainWindow::confirmRunInMemory(const QString& action) {
  if (!run_in_memory_ && !pending_sweep_)
    return true;
  const QString what = run_in_memory_ && pending_sweep_ ? tr("The run shown and the last sweep are")
                       : run_in_memory_                 ? tr("The run shown is")
                                                        : tr("The last sweep is");
  const QMessageBox::StandardButton answer = QMessageBox::question(
      this, tr("Not in a session file"),
      tr("%1 kept in memory only (computed with no session file): %2 loses it. Go on anyway? "
         "(To keep it, cancel and use File > Save session as.)")
          .arg(what, action),
      QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Cancel);
  return answer == QMessageBox::Discard;
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!confirmUnsavedRotor() || !confirmRunInMemory(tr("closing the window"))) {
    event->ignore();
    return;
  }
  if (controller_->isRunning())
    showMessage(tr("Stopping the run..."));
  controller_->stopAndWait();
  event->accept();
}

}  // namespace rotorstudio::ui
