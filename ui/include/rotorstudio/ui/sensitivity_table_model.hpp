#pragma once
// SensitivityTableModel: a design's sensitivities (study::DesignSensitivities) as a read-only
// table, one row per design variable (EIy, EIz, GJ, mass) and one column per output (the six
// 4/rev hub loads, the Euclidean and the min-max objective). Each cell is the elasticity
// (x / f) df/dx, dimensionless: the percent change of the output for a 1 % change of the
// variable, so that variables and outputs of different units compare. The tooltip gives the
// derivative itself (per model unit of the variable) and its step-halving estimate; the
// background is tinted by the elasticity's sign and size (red raises, blue lowers).
#include <QAbstractTableModel>

#include <optional>

#include "rotorstudio/study/design_sensitivity.hpp"

namespace rotorstudio::ui {

class SensitivityTableModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  static constexpr int kOutputs = 8;  // Fx .. Mz, Euclidean, min-max

  using QAbstractTableModel::QAbstractTableModel;

  // The sensitivities of a design and the baseline's normalised loads (the min-max objective's
  // reference); clear(): none.
  void setSensitivities(const study::DesignSensitivities& s, const loads::LoadVector& baseline);
  void clear();
  bool empty() const { return !sensitivities_.has_value(); }

  // The elasticity of output `column` to variable `row` (0 when the output is zero).
  double elasticity(int row, int column) const;

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation,
                      int role = Qt::DisplayRole) const override;

 private:
  // The design's value of output `column`, and the derivative of it to variable `row`.
  double output(int column) const;
  const study::Derivative& derivative(int row, int column) const;

  std::optional<study::DesignSensitivities> sensitivities_;
  loads::LoadVector baseline_{};
};

}  // namespace rotorstudio::ui
