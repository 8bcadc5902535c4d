#pragma once
// RunsList: the runs of the open session (database::Session::runs()), newest last, one line each
// with its id, status, generations and best objective (and why, for an interrupted or failed run).
// Selecting a run emits runSelected with its id; the list holds copies of the records and reads
// nothing itself.
#include <QListWidget>

#include <vector>

#include "rotorstudio/database/session.hpp"

namespace rotorstudio::ui {

class RunsList : public QListWidget {
  Q_OBJECT

 public:
  explicit RunsList(QWidget* parent = nullptr);

  // Replaces the list; the run selected before stays selected if it is still there.
  void setRuns(const std::vector<database::RunRecord>& runs);
  // Selects run `id` (no effect for an id not listed).
  void selectRun(long long id);
  // The selected run's id, or 0.
  long long selectedRun() const;
  // Whether the selected run can be resumed (see resumable).
  bool selectedRunResumable() const;
  // A run that did not finish and that no process is writing: stopped, interrupted (its process
  // is gone), failed. Completed and stalled runs are finished; a running one is being written.
  static bool resumable(const database::RunRecord& run);
  // The one-line text of a run.
  static QString describe(const database::RunRecord& run);

 signals:
  void runSelected(qint64 run_id);
};

}  // namespace rotorstudio::ui
