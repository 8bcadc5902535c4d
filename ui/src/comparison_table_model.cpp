#include "rotorstudio/ui/comparison_table_model.hpp"

#include <QColor>
#include <QLocale>

#include "rotorstudio/loads/load_vector.hpp"

namespace rotorstudio::ui {

namespace {

const QColor kWarningBackground(255, 221, 221);
const QColor kWarningText(150, 0, 20);

}  // namespace

void ComparisonTableModel::setComparison(const Comparison& comparison) {
  beginResetModel();
  comparison_ = comparison;
  endResetModel();
}

int ComparisonTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() || comparison_.columns.empty()
             ? 0
             : kFirstConstraintRow + static_cast<int>(comparison_.constraints.size());
}

int ComparisonTableModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(comparison_.columns.size());
}

QVariant ComparisonTableModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.model() != this || index.row() >= rowCount() ||
      index.column() >= columnCount())
    return {};
  const auto k = static_cast<std::size_t>(index.column());
  const ComparisonColumn& column = comparison_.columns[k];
  const study::ConstraintValue* constraint = constraintAt(column, index.row());
  const bool warn = (index.row() == kObjectiveRow && worseThanBaseline(comparison_, k)) ||
                    (constraint && constraint->violation > 0.0);
  switch (role) {
    case Qt::DisplayRole:
      return text(column, index.row(), index.column() == 0);
    case Qt::ToolTipRole:
      if (constraint)
        return QString::fromStdString(constraint->detail);
      if (warn)
        return worseThanBaselineText(comparison_, k);
      return column.result.converged ? QVariant() : QString::fromStdString(column.result.failure);
    case Qt::BackgroundRole:
      return warn ? QVariant(kWarningBackground) : QVariant();
    case Qt::ForegroundRole:
      return warn ? QVariant(kWarningText) : QVariant();
    case Qt::TextAlignmentRole:
      return QVariant::fromValue(Qt::Alignment(Qt::AlignRight | Qt::AlignVCenter));
    default:
      return {};
  }
}

const study::ConstraintValue* ComparisonTableModel::constraintAt(const ComparisonColumn& column,
                                                                 int row) const {
  const int i = row - kFirstConstraintRow;
  if (i < 0 || i >= static_cast<int>(comparison_.constraints.size()))
    return nullptr;
  const std::string name = comparison_.constraints[static_cast<std::size_t>(i)].name;
  for (const study::ConstraintValue& v : column.constraints.values) {
    if (v.name == name)
      return &v;
  }
  return nullptr;
}

QString ComparisonTableModel::text(const ComparisonColumn& column, int row, bool reference) const {
  const QLocale c = QLocale::c();
  const study::DesignResult& r = column.result;
  if (row >= kFirstConstraintRow) {
    const study::ConstraintValue* v = constraintAt(column, row);
    if (!v)
      return QStringLiteral("-");
    return tr("%1 (margin %2%3)")
        .arg(c.toString(v->value, 'f', 3), v->margin >= 0.0 ? QStringLiteral("+") : QString(),
             c.toString(v->margin, 'f', 3));
  }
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
  if (section < 0)
    return {};
  if (orientation == Qt::Horizontal && section < columnCount()) {
    const auto k = static_cast<std::size_t>(section);
    const bool warn = worseThanBaseline(comparison_, k);
    if (role == Qt::DisplayRole)
      return warn ? QStringLiteral("\u26a0 ") + comparison_.columns[k].label
                  : comparison_.columns[k].label;
    if (role == Qt::ToolTipRole && warn)
      return worseThanBaselineText(comparison_, k);
    return {};
  }
  if (role != Qt::DisplayRole || orientation == Qt::Horizontal)
    return {};
  if (section >= rowCount())
    return {};
  if (section == kObjectiveRow)
    return tr("objective J");
  if (section == kTrimRow)
    return tr("trimmed");
  if (section >= kFirstConstraintRow) {
    const study::ConstraintInfo& info =
        comparison_.constraints[static_cast<std::size_t>(section - kFirstConstraintRow)];
    return tr("%1 (%2)").arg(tr(info.label), tr(info.unit));
  }
  return tr("4/rev %1")
      .arg(QString::fromLatin1(loads::kLoadNames[static_cast<std::size_t>(section)]));
}

}  // namespace rotorstudio::ui
