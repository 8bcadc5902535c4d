#include "rotorstudio/ui/runs_list.hpp"

#include <QLocale>
#include <QSignalBlocker>

#include <algorithm>
#include <cmath>

namespace rotorstudio::ui {

namespace {

constexpr int kRunIdRole = Qt::UserRole;
constexpr int kResumableRole = Qt::UserRole + 1;

}  // namespace

RunsList::RunsList(QWidget* parent) : QListWidget(parent) {
  setObjectName(QStringLiteral("runsList"));
  setSelectionMode(QAbstractItemView::SingleSelection);
  setAlternatingRowColors(true);
  setWordWrap(true);
  setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  connect(this, &QListWidget::itemSelectionChanged, this, [this] {
    if (const long long id = selectedRun(); id != 0)
      emit runSelected(id);
  });
}

QString RunsList::describe(const database::RunRecord& run) {
  const QLocale c = QLocale::c();
  const QString best = std::isfinite(run.best_objective) && run.last_generation >= 0
                           ? c.toString(run.best_objective, 'f', 4)
                           : QStringLiteral("-");
  QString text = tr("Run %1: %2, gen. %3/%4, J %5")
                     .arg(run.id)
                     .arg(QString::fromStdString(run.status))
                     .arg(std::max(run.last_generation, 0))
                     .arg(run.generations)
                     .arg(best);
  if (run.status == "interrupted")
    text += tr(" (its process ended without finishing it: resume it to go on)");
  if (!run.failure.empty())
    text += tr(" (%1)").arg(QString::fromStdString(run.failure));
  return text;
}

void RunsList::setRuns(const std::vector<database::RunRecord>& runs) {
  const long long selected = selectedRun();
  {
    const QSignalBlocker block(this);
    clear();
    for (const database::RunRecord& run : runs) {
      auto* item = new QListWidgetItem(describe(run), this);
      item->setData(kRunIdRole, run.id);
      item->setData(kResumableRole, resumable(run));
      item->setToolTip(tr("seed %1, population %2, %3 evaluations (%4 computed), %5 s, started %6")
                           .arg(run.seed)
                           .arg(run.population)
                           .arg(run.evaluations)
                           .arg(run.computed)
                           .arg(QLocale::c().toString(run.wall_s, 'f', 1))
                           .arg(QString::fromStdString(run.started_at)));
    }
  }
  selectRun(selected);
}

void RunsList::selectRun(long long id) {
  for (int i = 0; i < count(); ++i) {
    if (item(i)->data(kRunIdRole).toLongLong() == id) {
      setCurrentRow(i);
      return;
    }
  }
}

bool RunsList::resumable(const database::RunRecord& run) {
  return run.status != "completed" && run.status != "stalled" && run.status != "running";
}

bool RunsList::selectedRunResumable() const {
  const QList<QListWidgetItem*> selected = selectedItems();
  return !selected.isEmpty() && selected.front()->data(kResumableRole).toBool();
}

long long RunsList::selectedRun() const {
  const QList<QListWidgetItem*> selected = selectedItems();
  return selected.isEmpty() ? 0 : selected.front()->data(kRunIdRole).toLongLong();
}

}  // namespace rotorstudio::ui
