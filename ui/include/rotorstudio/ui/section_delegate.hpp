#pragma once
// SectionDelegate: the editor of a blade property cell: a line edit with a C-locale
// QDoubleValidator (scientific notation allowed) over the range of its column (sectionColumns():
// stations in [0, 1], stiffness and mass not negative, offsets any). Text the validator does not
// accept is refused with a message (refused) and the model is not touched; accepted numbers go to
// the model, which checks the rest (positive stiffness and mass, increasing stations).
#include <QStyledItemDelegate>

namespace rotorstudio::ui {

class SectionDelegate : public QStyledItemDelegate {
  Q_OBJECT

 public:
  using QStyledItemDelegate::QStyledItemDelegate;

  QWidget* createEditor(QWidget* parent, const QStyleOptionViewItem& option,
                        const QModelIndex& index) const override;
  void setEditorData(QWidget* editor, const QModelIndex& index) const override;
  void setModelData(QWidget* editor, QAbstractItemModel* model,
                    const QModelIndex& index) const override;

 signals:
  void refused(const QString& message) const;
};

}  // namespace rotorstudio::ui
