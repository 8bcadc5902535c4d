#include "rotorstudio/ui/sensitivity_table_model.hpp"

#include <QColor>
#include <QLocale>

#include <algorithm>
#include <cmath>

#include "rotorstudio/loads/load_vector.hpp"
#include "rotorstudio/optim/objectives.hpp"

namespace rotorstudio::ui {

void SensitivityTableModel::setSensitivities(const study::DesignSensitivities& s,
                                             const loads::LoadVector& baseline) {
  beginResetModel();
  sensitivities_ = s;
  baseline_ = baseline;
  endResetModel();
}

void SensitivityTableModel::clear() {
  beginResetModel();
  sensitivities_.reset();
  endResetModel();
}

int SensitivityTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() || !sensitivities_ ? 0 : 4;
}

int SensitivityTableModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() || !sensitivities_ ? 0 : kOutputs;
}

double SensitivityTableModel::output(int column) const {
  const loads::LoadVector& f = sensitivities_->design.normalized;
  if (column < 6)
    return f[static_cast<std::size_t>(column)];
  return column == 6 ? optim::euclideanObjective(f) : optim::minMaxObjective(f, baseline_);
}

const study::Derivative& SensitivityTableModel::derivative(int row, int column) const {
  const study::VariableSensitivity& v = sensitivities_->variables[static_cast<std::size_t>(row)];
  if (column < 6)
    return v.loads[static_cast<std::size_t>(column)];
  return column == 6 ? v.euclidean : v.minmax;
}

double SensitivityTableModel::elasticity(int row, int column) const {
  const double f = output(column);
  if (f == 0.0)
    return 0.0;
  return sensitivities_->variables[static_cast<std::size_t>(row)].value / f *
         derivative(row, column).h;
}

QVariant SensitivityTableModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.model() != this || index.row() >= rowCount() ||
      index.column() >= columnCount())
    return {};
  const QLocale c = QLocale::c();
  const double e = elasticity(index.row(), index.column());
  switch (role) {
    case Qt::DisplayRole:
      return c.toString(e, 'f', 2);
    case Qt::ToolTipRole: {
      const study::Derivative& d = derivative(index.row(), index.column());
      return tr("d%1 / d%2 = %3 per model unit (step h), %4 with h / 2")
          .arg(headerData(index.column(), Qt::Horizontal).toString(),
               headerData(index.row(), Qt::Vertical).toString(), c.toString(d.h, 'g', 5),
               c.toString(d.half, 'g', 5));
    }
    case Qt::BackgroundRole: {
      const int strength = static_cast<int>(std::min(1.0, std::abs(e) / 2.0) * 150.0);
      return e >= 0.0 ? QColor(255, 255 - strength, 255 - strength)
                      : QColor(255 - strength, 255 - strength, 255);
    }
    case Qt::TextAlignmentRole:
      return QVariant::fromValue(Qt::Alignment(Qt::AlignRight | Qt::AlignVCenter));
    default:
      return {};
  }
}

QVariant SensitivityTableModel::headerData(int section, Qt::Orientation orientation,
                                           int role) const {
  if (role != Qt::DisplayRole || section < 0)
    return {};
  if (orientation == Qt::Vertical)
    return section < 4
               ? QString::fromLatin1(model::kDesignVariableNames[static_cast<std::size_t>(section)])
               : QVariant();
  if (section < 6)
    return tr("4/rev %1")
        .arg(QString::fromLatin1(loads::kLoadNames[static_cast<std::size_t>(section)]));
  if (section == 6)
    return tr("J Euclidean");
  return section == 7 ? tr("J min-max") : QVariant();
}

}  // namespace rotorstudio::ui
