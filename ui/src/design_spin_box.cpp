#include "rotorstudio/ui/design_spin_box.hpp"

#include <QDoubleSpinBox>
#include <QLocale>

#include <algorithm>
#include <cmath>

namespace rotorstudio::ui {

namespace {

// Enough decimals for three significant digits of 5 % steps of `baseline`.
int decimalsFor(double baseline) {
  const double step = 0.05 * baseline;
  const int d = 3 - static_cast<int>(std::floor(std::log10(step)));
  return std::clamp(d, 2, 8);
}

}  // namespace

QDoubleSpinBox* designSpinBox(double baseline, QWidget* parent) {
  auto* box = new QDoubleSpinBox(parent);
  box->setLocale(QLocale::c());
  box->setDecimals(decimalsFor(baseline));
  box->setRange(std::pow(10.0, -box->decimals()), 1000.0 * baseline);
  box->setSingleStep(0.05 * baseline);
  box->setKeyboardTracking(false);
  box->setAccelerated(true);
  return box;
}

QDoubleSpinBox* settingSpinBox(double low, double high, int decimals, double step,
                               QWidget* parent) {
  auto* box = new QDoubleSpinBox(parent);
  box->setLocale(QLocale::c());
  box->setRange(low, high);
  box->setDecimals(decimals);
  box->setSingleStep(step);
  box->setKeyboardTracking(false);
  return box;
}

}  // namespace rotorstudio::ui
