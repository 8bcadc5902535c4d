#include "rotorstudio/ui/rotor_form.hpp"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLocale>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QVBoxLayout>

#include <cmath>

#include "rotorstudio/ui/rotor_document.hpp"
#include "rotorstudio/ui/rotor_parameters.hpp"

namespace rotorstudio::ui {

namespace {

using Kind = RotorParameter::Kind;

const RotorParameter& parameterAt(int index) {
  return rotorParameters().at(static_cast<std::size_t>(index));
}

}  // namespace

RotorForm::RotorForm(RotorDocument* document, QWidget* parent)
    : QWidget(parent), document_(document) {
  setObjectName(QStringLiteral("rotorForm"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  QGroupBox* group = nullptr;
  QFormLayout* form = nullptr;
  const auto& parameters = rotorParameters();
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    if (!group || group->title() != parameters[i].group) {
      group = new QGroupBox(parameters[i].group, this);
      form = new QFormLayout(group);
      layout->addWidget(group);
    }
    QWidget* editor = makeEditor(static_cast<int>(i), group);
    editor->setToolTip(parameters[i].key);
    form->addRow(parameters[i].label, editor);
    editors_.push_back(editor);
  }
  layout->addStretch(1);
  showAll();
  connect(document_, &RotorDocument::parameterChanged, this, &RotorForm::showValue);
  connect(document_, &RotorDocument::loaded, this, &RotorForm::showAll);
}

int RotorForm::indexOf(const QString& key) {
  const auto& parameters = rotorParameters();
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    if (parameters[i].key == key)
      return static_cast<int>(i);
  }
  return -1;
}

QWidget* RotorForm::makeEditor(int index, QWidget* parent) {
  const RotorParameter& p = parameterAt(index);
  QWidget* editor = nullptr;
  switch (p.kind) {
    case Kind::Real: {
      auto* box = new QDoubleSpinBox(parent);
      box->setLocale(QLocale::c());
      box->setDecimals(p.decimals);
      box->setRange(p.lowest, p.highest);
      box->setSingleStep(std::pow(10.0, 1 - p.decimals));
      box->setKeyboardTracking(false);
      connect(box, &QDoubleSpinBox::valueChanged, this,
              [this, index](double v) { edit(index, v); });
      editor = box;
      break;
    }
    case Kind::Integer: {
      auto* box = new QSpinBox(parent);
      box->setLocale(QLocale::c());
      box->setRange(static_cast<int>(p.lowest), static_cast<int>(p.highest));
      box->setKeyboardTracking(false);
      connect(box, &QSpinBox::valueChanged, this, [this, index](int v) { edit(index, v); });
      editor = box;
      break;
    }
    case Kind::Choice: {
      auto* box = new QComboBox(parent);
      box->addItems(p.choices);
      connect(box, &QComboBox::currentIndexChanged, this, [this, index](int v) { edit(index, v); });
      editor = box;
      break;
    }
  }
  editor->setObjectName(p.key);
  return editor;
}

void RotorForm::showValue(int index) {
  const double v = parameterAt(index).get(document_->rotor());
  QWidget* editor = editors_.at(static_cast<std::size_t>(index));
  const QSignalBlocker block(editor);
  if (auto* real = qobject_cast<QDoubleSpinBox*>(editor))
    real->setValue(v);
  else if (auto* integer = qobject_cast<QSpinBox*>(editor))
    integer->setValue(static_cast<int>(std::lround(v)));
  else if (auto* choice = qobject_cast<QComboBox*>(editor))
    choice->setCurrentIndex(static_cast<int>(std::lround(v)));
}

void RotorForm::showAll() {
  for (std::size_t i = 0; i < editors_.size(); ++i)
    showValue(static_cast<int>(i));
}

void RotorForm::edit(int index, double value) {
  const QString problem = document_->setValue(RotorValueKey::parameter(index), value);
  if (problem.isEmpty())
    return;
  showValue(index);
  emit editRefused(problem);
}

}  // namespace rotorstudio::ui
