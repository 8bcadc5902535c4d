#pragma once
// Writing a test input file (a broken rotor file, a corrupt session) in one call.
#include <QByteArray>
#include <QFile>
#include <QString>

namespace rotorstudio::ui::testing {

// Writes `bytes` to `path` (replacing it); returns whether all were written.
inline bool writeFile(const QString& path, const QByteArray& bytes) {
  QFile file(path);
  return file.open(QIODevice::WriteOnly | QIODevice::Truncate) && file.write(bytes) == bytes.size();
}

// 4 KiB that no SQLite database starts with.
inline QByteArray corruptSessionBytes() {
  return QByteArray(4096, 'x');
}

}  // namespace rotorstudio::ui::testing
