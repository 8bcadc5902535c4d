#include "rotorstudio/ui/comparison_table_model.hpp"

#include <QLocale>

#include "rotorstudio/loads/load_vector.hpp"

namespace rotorstudio::ui {

namespace {

constexpr int kRows = 8;

}  // namespace

void ComparisonTableModel::setComparison(const Comparison& comparison) {
  beginResetModel();
  comparison_ = comparison;
  endResetModel();
}

int ComparisonTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() || comparison_.columns.empty() ? 0 : kRows;
}

int ComparisonTableModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(comparison_.columns.size());
}

QVariant ComparisonTableModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.model() != this || index.row() >= rowCount() ||
      index.column() >= columnCount())
    return {};
  const ComparisonColumn& column = comparison_.columns[static_cast<std::size_t>(index.column())];
  switch (role) {
    case Qt::DisplayRole:
      return text(column, index.row(), index.column() == 0);
    case Qt::ToolTipRole:
      return column.result.converged ? QVariant() : QString::fromStdString(column.result.failure);
    case Qt::TextAlignmentRole:
      return QVariant::fromValue(Qt::Alignment(Qt::AlignRight | Qt::AlignVCenter));
    default:
      return {};
  }
}

QString ComparisonTableModel::text(const ComparisonColumn& column, int row, bool reference) const {
  const QLocale c = QLocale::c();
  const study::DesignResult& r = column.result;
  if (row == kTrimRow)
    return r.converged ? tr("yes, %1 iterations").arg(r.trim_iterations) : tr("no");
  if (!r.converged)
    return QStringLiteral("-");
  if (row == kObjectiveRow)
    return c.toString(column.objective, 'f', 4);
  const auto load = static_cast<std::size_t>(row);
  const QString amplitude = c.toString(r.normalized[load], 'g', 4);
  if (reference)
    return amplitude;
  return QStringLiteral("%1 (%2 %)")
      .arg(amplitude, c.toString(-column.reduction_percent[load], 'f', 1));
}

QVariant ComparisonTableModel::headerData(int section, Qt::Orientation orientation,
                                          int role) const {
  if (role != Qt::DisplayRole || section < 0)
    return {};
  if (orientation == Qt::Horizontal) {
    if (section >= columnCount())
      return {};
    return comparison_.columns[static_cast<std::size_t>(section)].label;
  }
  if (section >= rowCount())
    return {};
  if (section == kObjectiveRow)
    return tr("objective J");
  if (section == kTrimRow)
    return tr("trimmed");
  return tr("4/rev %1")
      .arg(QString::fromLatin1(loads::kLoadNames[static_cast<std::size_t>(section)]));
}

}  // namespace rotorstudio::ui
