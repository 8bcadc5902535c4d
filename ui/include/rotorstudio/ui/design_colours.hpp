#pragma once
// The colours of the four design variables (EIy, EIz, GJ, mass, in model::kDesignVariableNames
// order), the same in every plot that draws them.
#include <QColor>

#include <array>

namespace rotorstudio::ui {

inline const std::array<QColor, 4>& designColours() {
  static const std::array<QColor, 4> colours = {QColor(31, 119, 180), QColor(44, 160, 44),
                                                QColor(214, 39, 40), QColor(148, 103, 189)};
  return colours;
}

}  // namespace rotorstudio::ui
