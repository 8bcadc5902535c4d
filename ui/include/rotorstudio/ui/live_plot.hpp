#pragma once
// LivePlot: a QwtPlot whose data setters only mark it dirty; replotIfDirty() (called by a
// PlotRefresher's timer) redraws it at most once per tick, however many updates arrived. Each
// plot exports itself as an image (PNG, SVG or PDF by the file's suffix, QwtPlotRenderer, with
// the size, resolution and title asked by an ImageExportDialog) and its data as CSV; both are in
// the plot's context menu.
#include <qwt_plot.h>

#include <QString>

#include <vector>

#include "rotorstudio/ui/image_export.hpp"

class QwtPlotGrid;
class QwtPlotTextLabel;

namespace rotorstudio::ui {

class LivePlot : public QwtPlot {
  Q_OBJECT

 public:
  explicit LivePlot(const QString& title, QWidget* parent = nullptr);

  // Redraws if the data changed since the last redraw; returns whether it did.
  bool replotIfDirty();
  bool isDirty() const { return dirty_; }
  // Redraws done by replotIfDirty so far (tests check that updates are coalesced).
  int replotCount() const { return replots_; }

  // The text centred on the canvas while the plot has nothing to show ("No run yet: press
  // Run"). The axes scaled to the data are hidden then, and the grid too: Qwt's scale of no data,
  // 0 to 1000, means nothing. Axes with a fixed range (azimuth 0-360 deg) stay.
  void setEmptyText(const QString& text);
  QString emptyText() const;
  // Whether the empty state (the text, no data axes) is shown.
  bool isEmptyShown() const { return !has_data_; }

  // The plot's data as CSV: a header line, then one line per point, C locale.
  virtual QString csv() const = 0;
  // What the plot shows beyond its title, for an exported image's title: the study, the run,
  // the design ("min-max objective, ...; run 3, best design").
  void setSubject(const QString& subject) { subject_ = subject; }
  const QString& subject() const { return subject_; }
  // The export the image dialog starts from: 160 x 100 mm at 300 dpi, titled with the plot's
  // title and its subject.
  ImageExport defaultExport() const;
  // Write the image (with `how`'s size, resolution and title: the plot's own title when empty)
  // or the CSV to `path`. Return an empty string on success, otherwise a message naming the file.
  QString exportImage(const QString& path, const ImageExport& how = {});
  QString exportCsv(const QString& path) const;

 signals:
  // After an export from the context menu: what was written, or why it failed.
  void exported(const QString& message);

 protected:
  void markDirty() { dirty_ = true; }
  // Called by the data setters: whether there is anything to show (see setEmptyText). A plot
  // starts with data; one with an empty state calls this from its constructor.
  void setHasData(bool has_data);
  void contextMenuEvent(QContextMenuEvent* event) override;

 private:
  bool dirty_ = false;
  int replots_ = 0;
  bool has_data_ = true;
  QwtPlotGrid* grid_ = nullptr;
  QwtPlotTextLabel* empty_label_ = nullptr;
  std::vector<QwtAxisId> hidden_axes_;  // by the empty state, shown again with data
  QString subject_;
};

// A number for CSV files: the shortest text that reads back to the same double (std::to_chars:
// "15", not "14.999999999999998"), C locale; "inf", "-inf" and "nan" spelled as such.
QString csvNumber(double value);

}  // namespace rotorstudio::ui
