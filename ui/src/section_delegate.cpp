#include "rotorstudio/ui/section_delegate.hpp"

#include <QDoubleValidator>
#include <QLineEdit>
#include <QLocale>

#include "rotorstudio/ui/rotor_value_key.hpp"
#include "rotorstudio/ui/section_columns.hpp"

namespace rotorstudio::ui {

namespace {

const SectionColumn& columnOf(const QModelIndex& index) {
  return sectionColumns().at(static_cast<std::size_t>(index.column()));
}

}  // namespace

QWidget* SectionDelegate::createEditor(QWidget* parent, const QStyleOptionViewItem& /*option*/,
                                       const QModelIndex& index) const {
  const SectionColumn& column = columnOf(index);
  auto* editor = new QLineEdit(parent);
  auto* validator = new QDoubleValidator(column.lowest(), column.highest(), 1000, editor);
  validator->setLocale(QLocale::c());
  validator->setNotation(QDoubleValidator::ScientificNotation);
  editor->setValidator(validator);
  editor->setFrame(false);
  editor->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
  return editor;
}

void SectionDelegate::setEditorData(QWidget* editor, const QModelIndex& index) const {
  const double value = index.data(Qt::EditRole).toDouble();
  static_cast<QLineEdit*>(editor)->setText(QLocale::c().toString(value, 'g', 12));
}

void SectionDelegate::setModelData(QWidget* editor, QAbstractItemModel* model,
                                   const QModelIndex& index) const {
  const auto* line = static_cast<QLineEdit*>(editor);
  if (!line->hasAcceptableInput()) {
    const SectionColumn& column = columnOf(index);
    const QLocale c = QLocale::c();
    emit refused(tr("rotor: %1: \"%2\" is not a number in [%3, %4]")
                     .arg(RotorValueKey::section(index.row(), index.column()).name(), line->text(),
                          c.toString(column.lowest(), 'g', 3),
                          c.toString(column.highest(), 'g', 3)));
    return;
  }
  model->setData(index, QLocale::c().toDouble(line->text()), Qt::EditRole);
}

}  // namespace rotorstudio::ui
