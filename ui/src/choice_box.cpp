#include "rotorstudio/ui/choice_box.hpp"

#include <QCoreApplication>

#include <cstddef>

namespace rotorstudio::ui {

namespace {

QString tr(const char* text) {
  return QCoreApplication::translate("rotorstudio::ui::ChoiceBox", text);
}

// Pairs the engine's keys with the labels, both in enumerator order.
template <class Keys>
std::vector<Choice> zip(const Keys& keys, std::initializer_list<QString> labels) {
  std::vector<Choice> choices;
  auto label = labels.begin();
  for (const char* key : keys)
    choices.push_back({key, label != labels.end() ? *label++ : QString::fromLatin1(key)});
  return choices;
}

}  // namespace

std::vector<Choice> inflowChoices() {
  return zip(model::kInflowNames,
             {tr("Uniform momentum"), tr("Linear (Drees)"), tr("Free vortex wake")});
}

std::vector<Choice> aerodynamicsChoices() {
  return zip(model::kAerodynamicsNames, {tr("Quasi-steady"), tr("Unsteady (indicial)")});
}

std::vector<Choice> optimizerChoices() {
  return zip(optim::kOptimizerNames,
             {tr("Paper's GA"), tr("CMA-ES"), tr("Differential evolution (SaDE)"),
              tr("NSGA-II (pareto objective)")});
}

std::vector<Choice> objectiveChoices() {
  return zip(study::kObjectiveNames,
             {tr("Euclidean"), tr("Min-max"), tr("Weighted"), tr("Pareto (NSGA-II)")});
}

QString labelOf(model::InflowKind inflow) {
  return inflowChoices().at(static_cast<std::size_t>(inflow)).label;
}

QString labelOf(model::Aerodynamics aerodynamics) {
  return aerodynamicsChoices().at(static_cast<std::size_t>(aerodynamics)).label;
}

QComboBox* choiceBox(const std::vector<Choice>& choices, QWidget* parent, const QString& name) {
  auto* box = new QComboBox(parent);
  for (std::size_t i = 0; i < choices.size(); ++i) {
    box->addItem(choices[i].label, static_cast<int>(i));
    box->setItemData(static_cast<int>(i), QString::fromLatin1(choices[i].key), kChoiceKeyRole);
  }
  box->setObjectName(name);
  return box;
}

void selectChoice(QComboBox* box, int value) {
  const int index = box->findData(value, kChoiceValueRole);
  if (index >= 0)
    box->setCurrentIndex(index);
}

}  // namespace rotorstudio::ui
