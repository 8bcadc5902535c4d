#include "rotorstudio/ui/section_table_model.hpp"

#include <QLocale>

#include "rotorstudio/ui/rotor_document.hpp"
#include "rotorstudio/ui/section_columns.hpp"

namespace rotorstudio::ui {

SectionTableModel::SectionTableModel(RotorDocument* document, QObject* parent)
    : QAbstractTableModel(parent), document_(document) {
  connect(document_, &RotorDocument::sectionValueChanged, this, [this](int row, int column) {
    const QModelIndex cell = index(row, column);
    emit dataChanged(cell, cell, {Qt::DisplayRole, Qt::EditRole});
  });
  connect(document_, &RotorDocument::stationAboutToBeInserted, this,
          [this](int row) { beginInsertRows({}, row, row); });
  connect(document_, &RotorDocument::stationInserted, this, [this] { endInsertRows(); });
  connect(document_, &RotorDocument::stationAboutToBeRemoved, this,
          [this](int row) { beginRemoveRows({}, row, row); });
  connect(document_, &RotorDocument::stationRemoved, this, [this] { endRemoveRows(); });
  connect(document_, &RotorDocument::aboutToLoad, this, [this] { beginResetModel(); });
  connect(document_, &RotorDocument::loaded, this, [this] { endResetModel(); });
}

bool SectionTableModel::inTable(const QModelIndex& index) const {
  return index.isValid() && index.model() == this && index.row() < rowCount() &&
         index.column() < columnCount();
}

int SectionTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : document_->stationCount();
}

int SectionTableModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : kSectionColumnCount;
}

QVariant SectionTableModel::data(const QModelIndex& index, int role) const {
  if (!inTable(index))
    return {};
  const double value = RotorValueKey::section(index.row(), index.column()).read(document_->rotor());
  switch (role) {
    case Qt::DisplayRole:
      return QLocale::c().toString(value, 'g', 6);
    case Qt::EditRole:
      return value;
    case Qt::TextAlignmentRole:
      return QVariant::fromValue(Qt::Alignment(Qt::AlignRight | Qt::AlignVCenter));
    default:
      return {};
  }
}

QVariant SectionTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation == Qt::Vertical) {
    if (role == Qt::DisplayRole && section >= 0 && section < rowCount())
      return section + 1;
    return {};
  }
  if (section < 0 || section >= kSectionColumnCount)
    return {};
  const SectionColumn& column = sectionColumns()[static_cast<std::size_t>(section)];
  if (role == Qt::DisplayRole)
    return column.key;
  if (role == Qt::ToolTipRole)
    return column.tooltip;
  return {};
}

Qt::ItemFlags SectionTableModel::flags(const QModelIndex& index) const {
  if (!inTable(index))
    return Qt::NoItemFlags;
  const bool end_station = index.row() == 0 || index.row() == rowCount() - 1;
  const bool fixed = index.column() == 0 && end_station;
  return Qt::ItemIsSelectable | Qt::ItemIsEnabled | (fixed ? Qt::NoItemFlags : Qt::ItemIsEditable);
}

bool SectionTableModel::setData(const QModelIndex& index, const QVariant& value, int role) {
  if (role != Qt::EditRole || !(flags(index) & Qt::ItemIsEditable))
    return false;
  const RotorValueKey key = RotorValueKey::section(index.row(), index.column());
  bool number = false;
  const double v = value.typeId() == QMetaType::QString
                       ? QLocale::c().toDouble(value.toString(), &number)
                       : value.toDouble(&number);
  const QString problem =
      number ? document_->setValue(key, v)
             : tr("rotor: %1: \"%2\" is not a number").arg(key.name(), value.toString());
  if (!problem.isEmpty()) {
    emit editRefused(problem);
    return false;
  }
  return true;
}

}  // namespace rotorstudio::ui
