#include "rotorstudio/ui/variable_editor.hpp"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QLabel>
#include <QLocale>

#include "rotorstudio/ui/design_spin_box.hpp"

namespace rotorstudio::ui {

VariableEditor::VariableEditor(const QString& name, double baseline, QGridLayout* grid, int row,
                               QWidget* parent)
    : QObject(parent), name_(name) {
  active_ = new QCheckBox(name, parent);
  active_->setToolTip(tr("Optimize %1 (otherwise it stays at the baseline %2)")
                          .arg(name, QLocale::c().toString(baseline, 'g', 4)));
  lower_ = designSpinBox(baseline, parent);
  upper_ = designSpinBox(baseline, parent);
  lower_->setObjectName(name + QStringLiteral("Lower"));
  upper_->setObjectName(name + QStringLiteral("Upper"));
  active_->setObjectName(name + QStringLiteral("Active"));
  grid->addWidget(active_, row, 0);
  grid->addWidget(lower_, row, 1);
  grid->addWidget(upper_, row, 2);
  connect(active_, &QCheckBox::toggled, this, [this] {
    updateEnabled();
    emit changed();
  });
  connect(lower_, &QDoubleSpinBox::valueChanged, this, &VariableEditor::changed);
  connect(upper_, &QDoubleSpinBox::valueChanged, this, &VariableEditor::changed);
}

void VariableEditor::setSpec(const study::VariableSpec& spec) {
  const QSignalBlocker block_active(active_), block_lower(lower_), block_upper(upper_);
  active_->setChecked(spec.active);
  lower_->setValue(spec.lower);
  upper_->setValue(spec.upper);
  updateEnabled();
  emit changed();
}

study::VariableSpec VariableEditor::spec() const {
  return {active_->isChecked(), lower_->value(), upper_->value()};
}

QString VariableEditor::problem() const {
  if (lower_->value() <= upper_->value())
    return {};
  const QLocale c = QLocale::c();
  return tr("%1: the lower bound %2 exceeds the upper bound %3")
      .arg(name_, c.toString(lower_->value(), 'g', 6), c.toString(upper_->value(), 'g', 6));
}

void VariableEditor::setEditable(bool editable) {
  editable_ = editable;
  updateEnabled();
}

void VariableEditor::updateEnabled() {
  active_->setEnabled(editable_);
  lower_->setEnabled(editable_ && active_->isChecked());
  upper_->setEnabled(editable_ && active_->isChecked());
}

}  // namespace rotorstudio::ui
