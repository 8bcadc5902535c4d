#include "rotorstudio/ui/recent_files.hpp"

#include <QFileInfo>
#include <QSettings>

namespace rotorstudio::ui {

namespace {

const QString kKey = QStringLiteral("recentSessions");
const QString kName = QStringLiteral("RotorStudio");  // organisation and application

}  // namespace

RecentFiles::RecentFiles(QObject* parent) : QObject(parent) {}

QStringList RecentFiles::files() const {
  return QSettings(kName, kName).value(kKey).toStringList();
}

void RecentFiles::add(const QString& path) {
  const QString absolute = QFileInfo(path).absoluteFilePath();
  QStringList list = files();
  list.removeAll(absolute);
  list.prepend(absolute);
  store(list.mid(0, kMaximum));
}

void RecentFiles::remove(const QString& path) {
  QStringList list = files();
  if (list.removeAll(QFileInfo(path).absoluteFilePath()) > 0)
    store(list);
}

void RecentFiles::clear() {
  store({});
}

void RecentFiles::store(const QStringList& list) {
  QSettings settings(kName, kName);
  if (list.isEmpty())
    settings.remove(kKey);
  else
    settings.setValue(kKey, list);
  emit changed();
}

}  // namespace rotorstudio::ui
