#pragma once
// standardShortcut: the platform's key sequences for a standard action, or `fallback` where the
// platform has none (QKeySequence::SaveAs is empty on most Linux desktops, Quit on the
// offscreen platform), so that every such menu item has a shortcut.
#include <QKeySequence>
#include <QList>

namespace rotorstudio::ui {

inline QList<QKeySequence> standardShortcut(QKeySequence::StandardKey key,
                                            const QKeySequence& fallback) {
  QList<QKeySequence> keys = QKeySequence::keyBindings(key);
  if (keys.isEmpty())
    keys.append(fallback);
  return keys;
}

}  // namespace rotorstudio::ui
