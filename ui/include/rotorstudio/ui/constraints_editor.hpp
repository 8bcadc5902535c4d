#pragma once
// ConstraintsEditor: the study's design constraints (study/design_constraints.hpp) as a group of
// rows, one per constraint, each switched on by its check box, with its bounds in their units:
// frequency placement (margin and highest frequency in /rev, rotor speed range in percent of the
// nominal), rotational inertia (least fraction of the baseline's), blade mass (fractions of the
// baseline's), collective (deg) and steady hub loads (largest change, a fraction of the thrust).
// What it does not show (the harmonics and the modes left out of frequency placement) is kept
// from the spec last set.
#include <QGroupBox>

#include <array>

#include "rotorstudio/study/design_constraints.hpp"

class QCheckBox;
class QDoubleSpinBox;

namespace rotorstudio::ui {

class ConstraintsEditor : public QGroupBox {
  Q_OBJECT

 public:
  explicit ConstraintsEditor(QWidget* parent = nullptr);

  void setConstraints(const study::ConstraintsSpec& spec);
  study::ConstraintsSpec constraints() const;
  void setEditable(bool editable);

  // Row k of study::kConstraintInfo: its switch, and its values in the order listed above.
  QCheckBox* enabledBox(std::size_t k) const { return enabled_.at(k); }
  QDoubleSpinBox* valueBox(std::size_t k, std::size_t i) const { return values_.at(k).at(i); }

 signals:
  void changed();

 private:
  void enableRows();

  std::array<QCheckBox*, 5> enabled_{};
  std::array<std::array<QDoubleSpinBox*, 4>, 5> values_{};  // unused slots stay null
  study::FrequencyPlacementSpec placement_;                 // its hidden settings
  bool editable_ = true;
};

}  // namespace rotorstudio::ui
