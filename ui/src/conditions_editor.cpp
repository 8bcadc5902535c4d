#include "rotorstudio/ui/conditions_editor.hpp"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QLabel>
#include <QPushButton>

#include "rotorstudio/ui/design_spin_box.hpp"

namespace rotorstudio::ui {

namespace {

constexpr std::size_t kMostConditions = 8;  // validateStudy's limit

}  // namespace

ConditionsEditor::ConditionsEditor(QWidget* parent)
    : QGroupBox(tr("Flight conditions of the objective (none: the rotor's own)"), parent) {
  setObjectName(QStringLiteral("conditionsEditor"));
  grid_ = new QGridLayout(this);
  combine_ = new QComboBox(this);
  combine_->setObjectName(QStringLiteral("conditionsCombine"));
  combine_->addItem(tr("weighted sum"), QString::fromLatin1(study::kConditionCombinationNames[0]));
  combine_->addItem(tr("worst"), QString::fromLatin1(study::kConditionCombinationNames[1]));
  combine_->setToolTip(
      tr("How the conditions' objectives combine, each over the baseline's at that condition"));
  add_ = new QPushButton(tr("Add condition"), this);
  add_->setObjectName(QStringLiteral("addCondition"));
  connect(add_, &QPushButton::clicked, this, [this] {
    if (rows_.empty()) {
      addRow(own_);
    } else {
      const Row& last = rows_.back();
      addRow({last.values[0]->value(), last.values[1]->value(), last.values[2]->value()});
    }
    emit changed();
  });
  connect(combine_, &QComboBox::currentIndexChanged, this, &ConditionsEditor::changed);
  layOut();
}

void ConditionsEditor::addRow(const study::ConditionSpec& c) {
  Row row;
  row.values = {settingSpinBox(0.0, 0.6, 3, 0.05, this), settingSpinBox(0.005, 0.2, 3, 0.005, this),
                settingSpinBox(0.0, 100.0, 2, 0.5, this)};
  row.values[0]->setPrefix(tr("mu "));
  row.values[1]->setPrefix(tr("CT/sigma "));
  row.values[2]->setPrefix(tr("weight "));
  row.values[0]->setValue(c.advance_ratio);
  row.values[1]->setValue(c.ct_over_sigma);
  row.values[2]->setValue(c.weight);
  row.remove = new QPushButton(tr("Remove"), this);
  for (QDoubleSpinBox* box : row.values)
    connect(box, &QDoubleSpinBox::valueChanged, this, &ConditionsEditor::changed);
  connect(row.remove, &QPushButton::clicked, this, [this, remove = row.remove] {
    for (std::size_t i = 0; i < rows_.size(); ++i) {
      if (rows_[i].remove == remove) {
        removeRow(i);
        emit changed();
        return;
      }
    }
  });
  rows_.push_back(row);
  layOut();
}

void ConditionsEditor::removeRow(std::size_t i) {
  for (QDoubleSpinBox* box : rows_[i].values)
    box->deleteLater();
  rows_[i].remove->deleteLater();
  rows_.erase(rows_.begin() + static_cast<std::ptrdiff_t>(i));
  layOut();
}

void ConditionsEditor::layOut() {
  for (std::size_t i = 0; i < rows_.size(); ++i) {
    const int r = static_cast<int>(i);
    for (std::size_t k = 0; k < rows_[i].values.size(); ++k) {
      rows_[i].values[k]->setObjectName(QStringLiteral("condition%1_%2").arg(i).arg(k));
      grid_->addWidget(rows_[i].values[k], r, static_cast<int>(k));
      rows_[i].values[k]->setEnabled(editable_);
    }
    grid_->addWidget(rows_[i].remove, r, 3);
    rows_[i].remove->setEnabled(editable_);
  }
  const int last = static_cast<int>(rows_.size());
  grid_->addWidget(add_, last, 0);
  grid_->addWidget(combine_, last, 1);
  add_->setEnabled(editable_ && rows_.size() < kMostConditions);
  combine_->setEnabled(editable_ && rows_.size() > 1);
}

void ConditionsEditor::setConditions(const std::vector<study::ConditionSpec>& conditions,
                                     study::ConditionCombination combine,
                                     const study::ConditionSpec& own) {
  const QSignalBlocker block(this);
  own_ = own;
  while (!rows_.empty())
    removeRow(rows_.size() - 1);
  for (const study::ConditionSpec& c : conditions)
    addRow(c);
  combine_->setCurrentIndex(static_cast<int>(combine));
  layOut();
}

std::vector<study::ConditionSpec> ConditionsEditor::conditions() const {
  std::vector<study::ConditionSpec> out;
  for (const Row& row : rows_)
    out.push_back({row.values[0]->value(), row.values[1]->value(), row.values[2]->value()});
  return out;
}

study::ConditionCombination ConditionsEditor::combination() const {
  return static_cast<study::ConditionCombination>(combine_->currentIndex());
}

void ConditionsEditor::setEditable(bool editable) {
  editable_ = editable;
  layOut();
}

QDoubleSpinBox* ConditionsEditor::valueBox(std::size_t row, std::size_t i) const {
  return rows_.at(row).values.at(i);
}

QPushButton* ConditionsEditor::removeButton(std::size_t row) const {
  return rows_.at(row).remove;
}

}  // namespace rotorstudio::ui
