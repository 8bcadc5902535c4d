#pragma once
// MainWindow: the RotorStudio main window. Left: the run settings (SettingsPanel), Run and Stop,
// a message area and the runs of the open session (RunsList). Right, in tabs: the live plots (GA
// convergence, 4/rev load reductions, the best design per generation over the baseline, the fan
// plot of the design shown, blade tip response and fixed-frame hub loads over azimuth, baseline
// against best), redrawn by a PlotRefresher, the rotor editor (RotorPanel over the window's
// RotorDocument: the rotor a Run uses) and the Explore tab (ExplorePanel: a design set by hand
// against the baseline and the shown run's best, and cross-evaluation with another inflow) and the
// Sweep tab (SweepPanel: 4/rev loads of chosen designs over advance ratio or CT/sigma, stored in
// the session, the session's last one shown when it is opened). The
// status bar shows the generation, the evaluation rate and the estimated time left. Edit > Undo and
// Redo act on the rotor's edits; the title marks unsaved rotor edits ([*]) until the rotor is
// exported or loaded. File > Save session as copies the open session (database backup API), or
// writes the runs kept in memory into a new one, and continues in it; File > Open recent lists the
// sessions used lately (RecentFiles). A run of the session that did not finish can be resumed from
// the runs list.
//
// Runs go through a RunController (a worker thread per run); the window reads the open session
// on its own read-only connection (GUI thread) for the runs list and for stored runs, while a
// run writes through the worker's connection (WAL). Without a session file a run is kept in
// memory only (closing the window then asks first; Save session as writes it into a session).
// A run of the open session that another process writes (the CLI, an MPI job) is followed live:
// the window reads the session again every second while such a run is running. Closing the
// window stops a run and waits for its thread.
#include <QMainWindow>
#include <QString>

#include <array>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "rotorstudio/database/sweep_record.hpp"

#include "rotorstudio/study/study_spec.hpp"
#include "rotorstudio/ui/progress_text.hpp"
#include "rotorstudio/ui/run_snapshot.hpp"

class QAction;
class QLabel;
class QMenu;
class QPushButton;
class QTabWidget;
class QTimer;

namespace rotorstudio::database {
class Session;
}

namespace rotorstudio::ui {

class AzimuthPlot;
class ConvergencePlot;
class DesignPlot;
class ExplorePanel;
class FanPlot;
class FrontPlot;
class LivePlot;
class MemoryRun;
class PlotRefresher;
class RecentFiles;
class ReductionPlot;
class RotorDocument;
class RotorPanel;
class RunController;
class RunsList;
class SettingsPanel;
class SweepPanel;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  // Opens an existing session: the study of its newest run (or, before any run, the study it was
  // created with) goes into the settings and the rotor editor, its runs into the list, and new
  // runs are added to it. Returns false, with the reason shown, for a file that is not a session
  // (or while a run is going).
  bool openSession(const QString& path);
  // Writes the open session to a new file at `path` and goes on in it (settings, rotor and plots
  // kept as they are); without a session file yet, creates one holding the settings as shown and
  // every run kept in memory since (MemoryRun::saveInto), the run shown then read from it.
  // Returns false, with the reason shown, when a run is going or the file exists or cannot be
  // written (nothing is left at `path` then).
  bool saveSessionAs(const QString& path);
  // Continues run `run_id` of the open session (RunController::resume).
  bool resumeRun(long long run_id);
  // New runs go to a session created at `path` by the first run (the file must not exist); with
  // runs kept in memory, the session is created at once holding them (saveSessionAs).
  bool newSession(const QString& path);
  const QString& sessionPath() const { return session_path_; }

  // Starts a run of the settings as shown. Returns false, with the reason shown, when the
  // settings are refused or a run is going.
  bool startRun();
  void stopRun();
  // The documentation demo: case II with quasi-steady aerodynamics, population 4, 2 generations.
  bool startDemoRun();

  // Brings the tab titled `title` (without its "&", case-insensitive) to the front; returns
  // false when there is none.
  bool showTab(const QString& title);

  // The last message shown in the message area (errors included).
  QString message() const;

  ConvergencePlot* convergencePlot() const { return convergence_plot_; }
  ReductionPlot* reductionPlot() const { return reduction_plot_; }
  DesignPlot* designPlot() const { return design_plot_; }
  FrontPlot* frontPlot() const { return front_plot_; }
  FanPlot* fanPlot() const { return fan_plot_; }
  AzimuthPlot* tipResponsePlot() const { return tip_plot_; }
  AzimuthPlot* hubLoadPlot() const { return hub_plot_; }
  SettingsPanel* settingsPanel() const { return settings_; }
  RunController* runController() const { return controller_; }
  RunsList* runsList() const { return runs_list_; }
  QPushButton* runButton() const { return run_button_; }
  QPushButton* stopButton() const { return stop_button_; }
  QPushButton* resumeButton() const { return resume_button_; }
  RecentFiles* recentFiles() const { return recent_; }
  QMenu* recentMenu() const { return recent_menu_; }
  PlotRefresher* plotRefresher() const { return refresher_; }
  RotorDocument* rotorDocument() const { return rotor_; }
  RotorPanel* rotorPanel() const { return rotor_panel_; }
  ExplorePanel* explorePanel() const { return explore_; }
  SweepPanel* sweepPanel() const { return sweep_; }
  // Whether the window polls its session for a run another process is writing.
  bool followsLiveRun() const;

 protected:
  // With rotor edits not exported (the undo stack is not clean) asks first: Save (the export
  // dialog; the window closes only if the rotor was written), Discard, or Cancel (it stays).
  // With a run kept in memory only (no session file), asks too: Discard or Cancel.
  void closeEvent(QCloseEvent* event) override;

 private:
  // Whether closing may go on as far as the rotor's unexported edits go (closeEvent).
  bool confirmUnsavedRotor();
  // Whether `action` (closing the window, opening a session) may go on as far as a run or a sweep
  // kept in memory only goes: asks, Discard or Cancel, when there is one.
  bool confirmRunInMemory(const QString& action);
  QWidget* buildControls(const study::StudySpec& study);
  QWidget* buildPlots();
  // The plots of the Plots tab, and the text they show while empty (LivePlot::setEmptyText).
  std::array<LivePlot*, 7> runPlots() const;
  // The front plot shown (with the study's objectives, empty) for a pareto study, hidden else.
  void prepareFrontPlot(const study::StudySpec& study);
  void setEmptyText(const QString& text);
  // What the plots show, for the titles of exported images: the study, the run (0: in memory).
  void setPlotsSubject(const QString& study_name, long long run_id);
  void buildMenus();
  // Shows `study` in the settings and loads its rotor into the rotor editor.
  void showStudy(const study::StudySpec& study);
  void showMessage(const QString& text, bool error = false);
  // An error that must be seen whatever tab is in front: the message area and the status bar,
  // and a message box titled `title` (window-modal, not waited for).
  void reportError(const QString& title, const QString& text);
  void setRunning(bool running);
  void updateTitle();
  // Undo and Redo name the edit they act on, and are off while a run is going (the rotor editor
  // is locked then).
  void updateUndoActions();
  // Reads the session's runs into the list, and follows those another process writes.
  void refreshRuns();
  // Polls the session (pollSession, every second) while a run of it that this window does not
  // run is running, and not otherwise.
  void followLiveRuns();
  // Reads the runs again: the list, the plots of the run shown when it gained a generation or
  // ended, and a message for every run that ended (completed, failed, interrupted: its process
  // gone). Stops polling once no run is running.
  void pollSession();
  static QString endedText(const database::RunRecord& run);
  // The status bar's generation of the run shown while another process writes it.
  void showLiveGeneration();
  void clearPlots();
  void openSessionDialog();
  // openSession from the menus: asks first over a run kept in memory (confirmRunInMemory).
  void openSessionAsked(const QString& path);
  void newSessionDialog();
  void saveSessionAsDialog();
  // A file name from a save dialog, with ".rotorstudy" added when it has no suffix (empty when
  // the dialog was cancelled).
  QString askNewSessionPath(const QString& title);
  void fillRecentMenu();
  // Reads the session at `path` on the window's connection and lists its runs; returns the
  // study to show (see openSession). Throws DatabaseError.
  // With `keep_plots` (Save As) the plots and the reductions seen stay as they are.
  study::StudySpec attachSession(const QString& path, bool keep_plots = false);
  // Creates a session at `target` for `study` holding memory_runs_; `shown` gets the id there of
  // the last one. Throws (and removes the file) when it cannot be written.
  void saveMemoryRuns(const std::filesystem::path& target, const study::StudySpec& study,
                      long long* shown);
  void updateResume();
  // Stores a finished sweep in the session file (a read-write connection of its own, for the
  // moment of the write); with no session file yet, keeps it (pending_sweep_) for the file a
  // Save As or the first run creates; not when another session was opened while it ran
  // (sweep_session_). The Sweep tab's message says which.
  void storeSweep(const database::SweepRecord& sweep);
  // Stores pending_sweep_ in the session file just made (Save As, a run's first write).
  void storePendingSweep();
  // The Sweep tab shows the open session's last stored sweep, or none.
  void showStoredSweep();
  void onRunStarted(qint64 run_id);
  // Opens the session file a run has just created (no effect with a session open or no file).
  void openCreatedSession();
  void onGeneration(const RunSnapshot& snapshot);
  void showProgress(const ProgressText& text);
  void onRunFailed(const QString& message);
  void onRunFinished(const RunSummary& summary);
  void showStoredRun(qint64 run_id);
  // The fan plot of the rotor being edited, at its baseline design.
  void showBaselineFan();
  // The study a Run would start now: the settings with the edited rotor.
  std::optional<study::StudySpec> currentStudy(QString* error);

  RotorDocument* rotor_ = nullptr;
  RotorPanel* rotor_panel_ = nullptr;
  ExplorePanel* explore_ = nullptr;
  SweepPanel* sweep_ = nullptr;
  QTabWidget* tabs_ = nullptr;
  SettingsPanel* settings_ = nullptr;
  QPushButton* run_button_ = nullptr;
  QPushButton* stop_button_ = nullptr;
  QPushButton* resume_button_ = nullptr;
  QMenu* recent_menu_ = nullptr;
  QAction* undo_ = nullptr;
  QAction* redo_ = nullptr;
  RecentFiles* recent_ = nullptr;
  QLabel* message_ = nullptr;
  RunsList* runs_list_ = nullptr;
  ConvergencePlot* convergence_plot_ = nullptr;
  ReductionPlot* reduction_plot_ = nullptr;
  DesignPlot* design_plot_ = nullptr;
  FrontPlot* front_plot_ = nullptr;  // a pareto run's front, below the others
  FanPlot* fan_plot_ = nullptr;
  AzimuthPlot* tip_plot_ = nullptr;
  AzimuthPlot* hub_plot_ = nullptr;
  QLabel* generation_label_ = nullptr;
  QLabel* rate_label_ = nullptr;
  QLabel* remaining_label_ = nullptr;
  RunController* controller_ = nullptr;
  PlotRefresher* refresher_ = nullptr;
  QTimer* live_timer_ = nullptr;  // pollSession, while another process writes a run of it

  QString session_path_;
  std::unique_ptr<database::Session> session_;  // read-only, GUI thread
  std::vector<database::RunRecord> seen_runs_;  // as last read from session_
  long long live_run_ = 0;                      // the session's id of the run going (0: none)
  int runs_before_ = 0;                         // runs listed when the last run started
  QString shown_study_;                         // the name of the study of the run shown
  bool run_in_memory_ = false;  // a run shown was started without a session file (not stored)
  // The runs kept in memory since the window last had no session file, oldest first (Save As).
  std::vector<std::shared_ptr<const MemoryRun>> memory_runs_;
  std::map<long long, std::array<double, 6>> reductions_;  // of runs seen live (not stored)
  std::optional<database::SweepRecord> pending_sweep_;     // computed with no session file yet
  QString sweep_session_;  // session_path_ when the sweep going started
};

}  // namespace rotorstudio::ui
