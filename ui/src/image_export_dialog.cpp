#include "rotorstudio/ui/image_export_dialog.hpp"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QSignalBlocker>
#include <QSpinBox>

namespace rotorstudio::ui {

namespace {

QDoubleSpinBox* sizeBox(QWidget* parent, const QString& name) {
  auto* box = new QDoubleSpinBox(parent);
  box->setLocale(QLocale::c());
  box->setRange(10.0, 20000.0);
  box->setDecimals(1);
  box->setKeyboardTracking(false);
  box->setObjectName(name);
  return box;
}

}  // namespace

ImageExportDialog::ImageExportDialog(const ImageExport& initial, QWidget* parent)
    : QDialog(parent) {
  setObjectName(QStringLiteral("imageExportDialog"));
  setWindowTitle(tr("Export image"));
  width_ = sizeBox(this, QStringLiteral("exportWidth"));
  height_ = sizeBox(this, QStringLiteral("exportHeight"));
  unit_ = new QComboBox(this);
  unit_->setObjectName(QStringLiteral("exportUnit"));
  unit_->addItems({tr("mm"), tr("px")});
  dpi_ = new QSpinBox(this);
  dpi_->setObjectName(QStringLiteral("exportDpi"));
  dpi_->setRange(50, 2400);
  dpi_->setSuffix(tr(" dpi"));
  dpi_->setValue(initial.dpi);
  dpi_->setToolTip(tr("The resolution of a PNG; SVG and PDF keep the size"));
  title_ = new QLineEdit(initial.title, this);
  title_->setObjectName(QStringLiteral("exportTitle"));
  title_->setMinimumWidth(420);

  auto* size = new QHBoxLayout;
  size->addWidget(width_, 1);  // width and height as wide as each other
  size->addWidget(new QLabel(QStringLiteral("\u00d7"), this));
  size->addWidget(height_, 1);
  size->addWidget(unit_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  auto* form = new QFormLayout(this);
  form->addRow(tr("Size (width \u00d7 height)"), size);
  form->addRow(tr("Resolution"), dpi_);
  form->addRow(tr("Title"), title_);
  form->addRow(buttons);

  showSize(initial.size_mm);
  connect(unit_, &QComboBox::currentIndexChanged, this, [this] { showSize(shown_mm_); });
  // In pixels the pixel count stays when the resolution changes (the size in mm follows).
  connect(dpi_, &QSpinBox::valueChanged, this, [this] { shown_mm_ = settings().size_mm; });
  for (QDoubleSpinBox* box : {width_, height_})
    connect(box, &QDoubleSpinBox::valueChanged, this, [this] { shown_mm_ = settings().size_mm; });
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
}

bool ImageExportDialog::inPixels() const {
  return unit_->currentIndex() == 1;
}

void ImageExportDialog::showSize(const QSizeF& size_mm) {
  shown_mm_ = size_mm;
  ImageExport e;
  e.size_mm = size_mm;
  e.dpi = dpi_->value();
  const QSizeF shown = inPixels() ? e.pixels() : size_mm;
  for (QDoubleSpinBox* box : {width_, height_}) {
    const QSignalBlocker quiet(box);
    box->setDecimals(inPixels() ? 0 : 1);
    box->setSuffix(inPixels() ? tr(" px") : tr(" mm"));
  }
  const QSignalBlocker quiet_width(width_), quiet_height(height_);
  width_->setValue(shown.width());
  height_->setValue(shown.height());
}

ImageExport ImageExportDialog::settings() const {
  ImageExport e;
  e.dpi = dpi_->value();
  const QSizeF shown(width_->value(), height_->value());
  e.size_mm = inPixels() ? ImageExport::millimetres(shown, e.dpi) : shown;
  e.title = title_->text();
  return e;
}

}  // namespace rotorstudio::ui
