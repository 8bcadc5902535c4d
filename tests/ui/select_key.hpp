#pragma once
// Selects a choice box's item by the engine's key ("uniform", "cmaes"), as files spell it; fails
// the test when no item carries it.
#include <QComboBox>
#include <QtTest>

#include "rotorstudio/ui/choice_box.hpp"

namespace rotorstudio::ui::testing {

inline bool selectKey(QComboBox* box, const char* key) {
  const int index = box->findData(QString::fromLatin1(key), kChoiceKeyRole);
  if (index < 0)
    return false;
  box->setCurrentIndex(index);
  return true;
}

inline QString currentKey(const QComboBox* box) {
  return box->currentData(kChoiceKeyRole).toString();
}

}  // namespace rotorstudio::ui::testing
