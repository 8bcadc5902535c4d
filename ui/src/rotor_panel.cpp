#include "rotorstudio/ui/rotor_panel.hpp"

#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QTableView>
#include <QVBoxLayout>

#include "rotorstudio/ui/blade_properties_plot.hpp"
#include "rotorstudio/ui/rotor_document.hpp"
#include "rotorstudio/ui/rotor_form.hpp"
#include "rotorstudio/ui/section_delegate.hpp"
#include "rotorstudio/ui/section_table_model.hpp"

namespace rotorstudio::ui {

namespace {

const QString kRotorFilter = QStringLiteral("Rotor files (*.rotor.json);;JSON files (*.json)");

}  // namespace

RotorPanel::RotorPanel(RotorDocument* document, QWidget* parent)
    : QWidget(parent), document_(document) {
  setObjectName(QStringLiteral("rotorPanel"));
  form_ = new RotorForm(document, this);
  auto* form_scroll = new QScrollArea(this);
  form_scroll->setWidget(form_);
  form_scroll->setWidgetResizable(true);
  form_scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  form_scroll->setMinimumWidth(form_->sizeHint().width() + 24);

  model_ = new SectionTableModel(document, this);
  auto* delegate = new SectionDelegate(this);
  table_ = new QTableView(this);
  table_->setObjectName(QStringLiteral("sectionTable"));
  table_->setModel(model_);
  table_->setItemDelegate(delegate);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->setAlternatingRowColors(true);

  add_ = new QPushButton(tr("Add station"), this);
  add_->setToolTip(
      tr("A new station midway between the selected one and the next, with "
         "interpolated properties"));
  remove_ = new QPushButton(tr("Remove station"), this);
  auto* import = new QPushButton(tr("Import rotor..."), this);
  auto* export_button = new QPushButton(tr("Export rotor..."), this);
  auto* buttons = new QHBoxLayout;
  for (QPushButton* b : {add_, remove_, import, export_button})
    buttons->addWidget(b);
  buttons->addStretch(1);

  message_ = new QLabel(this);
  message_->setObjectName(QStringLiteral("rotorMessage"));
  message_->setWordWrap(true);
  message_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  auto* table_side = new QVBoxLayout;
  table_side->addWidget(new QLabel(tr("Spanwise blade properties (nondimensional, linear "
                                      "between stations; double-click a cell to edit)"),
                                   this));
  table_side->addWidget(table_, 1);
  table_side->addLayout(buttons);
  table_side->addWidget(message_);
  properties_ = new BladePropertiesPlot(this);
  table_side->addWidget(properties_, 2);
  showBlade();
  auto* layout = new QHBoxLayout(this);
  layout->addWidget(form_scroll, 0);
  layout->addLayout(table_side, 1);

  connect(add_, &QPushButton::clicked, this, &RotorPanel::addStation);
  connect(remove_, &QPushButton::clicked, this, &RotorPanel::removeStation);
  connect(import, &QPushButton::clicked, this, &RotorPanel::importDialog);
  connect(export_button, &QPushButton::clicked, this, &RotorPanel::exportDialog);
  const auto refused = [this](const QString& text) { showMessage(text, true); };
  connect(form_, &RotorForm::editRefused, this, refused);
  connect(model_, &SectionTableModel::editRefused, this, refused);
  connect(delegate, &SectionDelegate::refused, this, refused);
  connect(document_, &RotorDocument::changed, this, [this] {
    message_->clear();
    showBlade();
  });
  connect(properties_, &LivePlot::exported, this,
          [this](const QString& text) { showMessage(text, false); });
}

void RotorPanel::setDesign(const std::optional<model::DesignVector>& design, const QString& label) {
  design_ = design;
  design_label_ = label;
  showBlade();
}

void RotorPanel::showBlade() {
  properties_->setBlade(document_->rotor(), design_, design_label_);
  properties_->replotIfDirty();  // one change at a time: no refresher needed
}

bool RotorPanel::importRotor(const QString& path) {
  const QString error = document_->importFile(path);
  if (!error.isEmpty()) {
    const QString text = tr("Not imported (the rotor is unchanged): %1").arg(error);
    showMessage(text, true);
    emit fileFailed(tr("Rotor not imported"), text);
    return false;
  }
  showMessage(tr("Imported %1").arg(path), false);
  emit imported(path);
  return true;
}

bool RotorPanel::exportRotor(const QString& path) {
  const QString error = document_->exportFile(path);
  if (!error.isEmpty()) {
    showMessage(error, true);
    emit fileFailed(tr("Rotor not exported"), error);
    return false;
  }
  showMessage(tr("Exported %1").arg(path), false);
  return true;
}

void RotorPanel::importDialog() {
  const QString path =
      QFileDialog::getOpenFileName(this, tr("Import rotor"), QString(), kRotorFilter);
  if (!path.isEmpty())
    importRotor(path);
}

void RotorPanel::exportDialog() {
  QString path = QFileDialog::getSaveFileName(
      this, tr("Export rotor"),
      QString::fromStdString(document_->rotor().name) + QStringLiteral(".rotor.json"),
      kRotorFilter);
  if (path.isEmpty())
    return;
  if (QFileInfo(path).suffix().isEmpty())
    path += QStringLiteral(".rotor.json");
  exportRotor(path);
}

int RotorPanel::selectedRow() const {
  const QModelIndexList rows = table_->selectionModel()->selectedRows();
  return rows.isEmpty() ? -1 : rows.front().row();
}

void RotorPanel::addStation() {
  const int selected = selectedRow();
  const int last = document_->stationCount() - 1;
  const int row = selected >= 0 && selected < last ? selected + 1 : last;
  if (const QString error = document_->insertStation(row); !error.isEmpty())
    showMessage(error, true);
  else
    table_->selectRow(row);
}

void RotorPanel::removeStation() {
  const int row = selectedRow();
  const QString error =
      row < 0 ? tr("Select the station to remove.") : document_->removeStation(row);
  if (!error.isEmpty())
    showMessage(error, true);
}

void RotorPanel::setEditable(bool editable) {
  for (QWidget* w : std::initializer_list<QWidget*>{form_, add_, remove_})
    w->setEnabled(editable);
  table_->setEditTriggers(editable ? QAbstractItemView::DoubleClicked |
                                         QAbstractItemView::EditKeyPressed |
                                         QAbstractItemView::AnyKeyPressed
                                   : QAbstractItemView::NoEditTriggers);
}

QString RotorPanel::message() const {
  return message_->text();
}

void RotorPanel::showMessage(const QString& text, bool error) {
  message_->setText(text);
  message_->setStyleSheet(error ? QStringLiteral("color: #b00020;") : QString());
}

}  // namespace rotorstudio::ui
