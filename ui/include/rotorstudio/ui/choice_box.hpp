#pragma once
// Combo boxes over the engine's enumerations (inflow, aerodynamics, optimizer, objective). Each
// item shows the name a person reads ("Linear (Drees)") and carries the enumerator's value (as
// int, Qt::UserRole) and its key as files and the command line spell it ("linear",
// kChoiceKeyRole): the key never shows, the name never goes into a file. Items are in enumerator
// order, so that an item's index is the enumerator's value.
#include <QComboBox>
#include <QString>

#include <vector>

#include "rotorstudio/model/analysis_settings.hpp"
#include "rotorstudio/optim/pagmo_optimizers.hpp"
#include "rotorstudio/study/study_spec.hpp"

namespace rotorstudio::ui {

inline constexpr int kChoiceValueRole = Qt::UserRole;
inline constexpr int kChoiceKeyRole = Qt::UserRole + 1;

struct Choice {
  const char* key;  // the engine's spelling (model::kInflowNames and the like)
  QString label;    // what the item shows
};

// The choices of each enumeration, in enumerator order.
std::vector<Choice> inflowChoices();
std::vector<Choice> aerodynamicsChoices();
std::vector<Choice> optimizerChoices();
std::vector<Choice> objectiveChoices();

// The name shown for one enumerator.
QString labelOf(model::InflowKind inflow);
QString labelOf(model::Aerodynamics aerodynamics);

QComboBox* choiceBox(const std::vector<Choice>& choices, QWidget* parent, const QString& name);
// Selects the item of enumerator value `value` (no effect for a value not listed).
void selectChoice(QComboBox* box, int value);

template <class Enum>
Enum selectedChoice(const QComboBox* box) {
  return static_cast<Enum>(box->currentData(kChoiceValueRole).toInt());
}

}  // namespace rotorstudio::ui
