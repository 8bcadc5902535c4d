#pragma once
// SectionTableModel: the spanwise blade property table (one row per station, one column per
// member of model::SectionProperties, sectionColumns()) as a view of a RotorDocument's rotor: it
// holds no copy of the data. setData goes through RotorDocument::setValue, so every accepted edit
// is validated and undoable; a refused one returns false, leaves the table as it was and emits
// editRefused with the reason. The x of the first and the last station (0 and 1) is not
// editable. Undo, redo and loads reach the table through the document's signals.
#include <QAbstractTableModel>

namespace rotorstudio::ui {

class RotorDocument;

class SectionTableModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  explicit SectionTableModel(RotorDocument* document, QObject* parent = nullptr);

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  // DisplayRole: the value, C locale, 6 significant digits; EditRole: the value as a double.
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation,
                      int role = Qt::DisplayRole) const override;
  Qt::ItemFlags flags(const QModelIndex& index) const override;
  // Accepts a double (or text the C locale reads as one) in EditRole.
  bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;

  RotorDocument* document() const { return document_; }

 signals:
  void editRefused(const QString& message);

 private:
  bool inTable(const QModelIndex& index) const;

  RotorDocument* document_;
};

}  // namespace rotorstudio::ui
