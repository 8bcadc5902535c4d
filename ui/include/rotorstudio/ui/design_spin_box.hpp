#pragma once
// C-locale spin boxes. designSpinBox: one for one design variable (a bound, or a value of a
// hand-set design): its step is 5 % of the rotor's baseline value of the variable, its precision
// three significant digits of that step, its range from the smallest positive value shown to 1000 x
// baseline.
class QDoubleSpinBox;
class QWidget;

namespace rotorstudio::ui {

QDoubleSpinBox* designSpinBox(double baseline, QWidget* parent);

// A C-locale spin box over [low, high] with `decimals` and `step`, taking a typed value when
// editing ends (no keyboard tracking): a setting's box (conditions, constraint bounds).
QDoubleSpinBox* settingSpinBox(double low, double high, int decimals, double step, QWidget* parent);

}  // namespace rotorstudio::ui
