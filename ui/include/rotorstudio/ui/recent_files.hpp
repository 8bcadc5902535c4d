#pragma once
// RecentFiles: the session files opened, created or saved lately, newest first, at most
// kMaximum, kept in the application's QSettings (organisation and application "RotorStudio",
// key "recentSessions") so that every window and the next start see them. It holds paths only;
// a path that no longer opens is dropped by remove().
#include <QObject>
#include <QStringList>

namespace rotorstudio::ui {

class RecentFiles : public QObject {
  Q_OBJECT

 public:
  static constexpr int kMaximum = 8;

  explicit RecentFiles(QObject* parent = nullptr);

  // Read from the settings on each call (another window may have changed them).
  QStringList files() const;
  // Puts `path` (made absolute) first; an older entry of it goes.
  void add(const QString& path);
  void remove(const QString& path);
  void clear();

 signals:
  void changed();

 private:
  void store(const QStringList& files);
};

}  // namespace rotorstudio::ui
