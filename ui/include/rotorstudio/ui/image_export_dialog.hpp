#pragma once
// ImageExportDialog: asks how to export a plot as an image (ImageExport): width and height in
// millimetres or pixels, the resolution (300 dpi by default) and the title to print, prefilled
// with the plot's title and what it shows (the study, the run, the design). Switching the unit
// converts the numbers, so the size stays what it was.
#include <QDialog>

#include "rotorstudio/ui/image_export.hpp"

class QComboBox;
class QDoubleSpinBox;
class QLineEdit;
class QSpinBox;

namespace rotorstudio::ui {

class ImageExportDialog : public QDialog {
  Q_OBJECT

 public:
  ImageExportDialog(const ImageExport& initial, QWidget* parent = nullptr);

  ImageExport settings() const;

  QDoubleSpinBox* widthBox() const { return width_; }
  QDoubleSpinBox* heightBox() const { return height_; }
  QComboBox* unitBox() const { return unit_; }
  QSpinBox* dpiBox() const { return dpi_; }
  QLineEdit* titleEdit() const { return title_; }

 private:
  bool inPixels() const;
  // Shows `size_mm` in the unit chosen.
  void showSize(const QSizeF& size_mm);

  QDoubleSpinBox* width_ = nullptr;
  QDoubleSpinBox* height_ = nullptr;
  QComboBox* unit_ = nullptr;
  QSpinBox* dpi_ = nullptr;
  QLineEdit* title_ = nullptr;
  QSizeF shown_mm_;  // the size shown, in millimetres (kept across unit and resolution changes)
};

}  // namespace rotorstudio::ui
