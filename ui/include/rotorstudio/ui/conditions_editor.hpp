#pragma once
// ConditionsEditor: the flight conditions of a study's objective (study::StudySpec::conditions)
// as rows of advance ratio, CT/sigma and weight, the first the primary condition, with "Add
// condition" (up to 8; a new row copies the last, or starts at the rotor's own condition) and a
// Remove button per row, and how they combine (weighted sum or worst). No row: the rotor's own
// flight condition alone, as the paper's studies run.
#include <QGroupBox>

#include <array>
#include <vector>

#include "rotorstudio/study/study_spec.hpp"

class QComboBox;
class QDoubleSpinBox;
class QGridLayout;
class QPushButton;

namespace rotorstudio::ui {

class ConditionsEditor : public QGroupBox {
  Q_OBJECT

 public:
  explicit ConditionsEditor(QWidget* parent = nullptr);

  // Shows `conditions` and `combine`; `own` is the rotor's own flight condition (a first new
  // row's values).
  void setConditions(const std::vector<study::ConditionSpec>& conditions,
                     study::ConditionCombination combine, const study::ConditionSpec& own);
  std::vector<study::ConditionSpec> conditions() const;
  study::ConditionCombination combination() const;
  void setEditable(bool editable);

  QPushButton* addButton() const { return add_; }
  QComboBox* combineBox() const { return combine_; }
  // Row i's boxes: 0 advance ratio, 1 CT/sigma, 2 weight; its Remove button.
  QDoubleSpinBox* valueBox(std::size_t row, std::size_t i) const;
  QPushButton* removeButton(std::size_t row) const;
  std::size_t rows() const { return rows_.size(); }

 signals:
  void changed();

 private:
  struct Row {
    std::array<QDoubleSpinBox*, 3> values{};
    QPushButton* remove = nullptr;
  };
  void addRow(const study::ConditionSpec& c);
  void removeRow(std::size_t i);
  void layOut();

  QGridLayout* grid_ = nullptr;
  QComboBox* combine_ = nullptr;
  QPushButton* add_ = nullptr;
  std::vector<Row> rows_;
  study::ConditionSpec own_;
  bool editable_ = true;
};

}  // namespace rotorstudio::ui
