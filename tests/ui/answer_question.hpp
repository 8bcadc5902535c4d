#pragma once
// Answering the window's modal questions in a test (closing with unsaved work asks first).
#include <QAbstractButton>
#include <QApplication>
#include <QMessageBox>
#include <QTimer>

namespace rotorstudio::ui::testing {

// Answers the next modal question box with `button` once it is shown; sets *asked then.
inline void answerNextQuestion(QMessageBox::StandardButton button, bool* asked) {
  QTimer::singleShot(0, [button, asked] {
    auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
    if (box == nullptr)
      return;  // no question: nothing to answer (a later close may still ask; the test checks)
    *asked = true;
    box->button(button)->click();
  });
}

}  // namespace rotorstudio::ui::testing
