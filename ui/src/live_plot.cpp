#include "rotorstudio/ui/live_plot.hpp"

#include <qwt_plot_grid.h>
#include <qwt_plot_renderer.h>
#include <qwt_plot_textlabel.h>
#include <qwt_text.h>

#include <QContextMenuEvent>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QTextStream>

#include <array>
#include <charconv>

#include "rotorstudio/ui/image_export_dialog.hpp"

namespace rotorstudio::ui {

LivePlot::LivePlot(const QString& title, QWidget* parent) : QwtPlot(parent) {
  QwtText text(title);
  QFont font = text.font();
  font.setPointSizeF(font.pointSizeF() * 1.05);
  font.setBold(true);
  text.setFont(font);
  text.setRenderFlags(Qt::AlignCenter | Qt::TextWordWrap);  // kept by later setTitle(QString)
  setTitle(text);
  setCanvasBackground(Qt::white);
  setAutoReplot(false);
  grid_ = new QwtPlotGrid;
  grid_->setMajorPen(QColor(220, 220, 220), 0.0, Qt::DotLine);
  grid_->attach(this);
  empty_label_ = new QwtPlotTextLabel;
  empty_label_->setVisible(false);
  empty_label_->attach(this);
  setMinimumSize(320, 220);
}

void LivePlot::setEmptyText(const QString& text) {
  QwtText label(text);
  QFont font = label.font();
  font.setPointSizeF(font.pointSizeF() * 1.3);
  label.setFont(font);
  label.setColor(QColor(110, 110, 110));
  label.setRenderFlags(Qt::AlignCenter | Qt::TextWordWrap);
  empty_label_->setText(label);
  markDirty();
}

QString LivePlot::emptyText() const {
  return empty_label_->text().text();
}

void LivePlot::setHasData(bool has_data) {
  if (has_data == has_data_)
    return;
  has_data_ = has_data;
  empty_label_->setVisible(!has_data);
  grid_->setVisible(has_data);
  if (has_data) {
    for (const QwtAxisId axis : hidden_axes_)
      setAxisVisible(axis, true);
    hidden_axes_.clear();
  } else {
    for (const QwtAxisId axis :
         {QwtAxis::YLeft, QwtAxis::YRight, QwtAxis::XBottom, QwtAxis::XTop}) {
      if (isAxisVisible(axis) && axisAutoScale(axis)) {
        setAxisVisible(axis, false);
        hidden_axes_.push_back(axis);
      }
    }
  }
  markDirty();
}

bool LivePlot::replotIfDirty() {
  if (!dirty_)
    return false;
  dirty_ = false;
  ++replots_;
  replot();
  return true;
}

ImageExport LivePlot::defaultExport() const {
  ImageExport how;
  how.title = subject_.isEmpty() ? title().text()
                                 : QStringLiteral("%1 \u2014 %2").arg(title().text(), subject_);
  return how;
}

QString LivePlot::exportImage(const QString& path, const ImageExport& how) {
  if (dirty_)
    replotIfDirty();
  QwtPlotRenderer renderer;
  renderer.setDiscardFlag(QwtPlotRenderer::DiscardBackground, false);
  QFile::remove(path);
  const QwtText own_title = title();
  if (!how.title.isEmpty()) {
    QwtText printed = own_title;
    printed.setText(how.title);
    setTitle(printed);
  }
  renderer.renderDocument(this, path, how.size_mm, how.dpi);
  setTitle(own_title);
  if (!QFileInfo(path).isFile() || QFileInfo(path).size() == 0)
    return QStringLiteral("%1: could not write the image").arg(path);
  return {};
}

QString LivePlot::exportCsv(const QString& path) const {
  QFile file(path);
  if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate | QIODevice::Text))
    return QStringLiteral("%1: could not write the file (%2)").arg(path, file.errorString());
  QTextStream(&file) << csv();
  return {};
}

void LivePlot::contextMenuEvent(QContextMenuEvent* event) {
  QMenu menu(this);
  const QAction* image = menu.addAction(tr("Export image (PNG, SVG, PDF)..."));
  const QAction* csv_action = menu.addAction(tr("Export data (CSV)..."));
  const QAction* chosen = menu.exec(event->globalPos());
  const QString base = objectName();
  QString path, error;
  if (chosen == image) {
    path = QFileDialog::getSaveFileName(
        this, tr("Export image"), base + QStringLiteral(".png"),
        tr("PNG image (*.png);;SVG drawing (*.svg);;PDF document (*.pdf)"));
    ImageExportDialog dialog(defaultExport(), this);
    if (!path.isEmpty() && dialog.exec() != QDialog::Accepted)
      path.clear();
    if (!path.isEmpty())
      error = exportImage(path, dialog.settings());
  } else if (chosen == csv_action) {
    path = QFileDialog::getSaveFileName(this, tr("Export data"), base + QStringLiteral(".csv"),
                                        tr("CSV file (*.csv)"));
    if (!path.isEmpty())
      error = exportCsv(path);
  }
  if (!path.isEmpty())
    emit exported(error.isEmpty() ? tr("Wrote %1").arg(path) : error);
}

QString csvNumber(double value) {
  std::array<char, 32> text{};
  const auto end = std::to_chars(text.data(), text.data() + text.size(), value).ptr;
  return QString::fromLatin1(text.data(), end - text.data());
}

}  // namespace rotorstudio::ui
