#pragma once
// RotorPanel: the rotor editor tab: the parameter form (RotorForm) beside the blade property
// table (SectionTableModel in a QTableView with a SectionDelegate), buttons to add and remove
// stations and to import and export rotor files, a message line that shows what was done or
// why an edit or a file was refused (naming the file, the key and the problem), and under them
// the spanwise properties the design scales (BladePropertiesPlot): the edited blade, and the
// design set by setDesign (the best of the run shown) applied to it.
#include <QString>
#include <QWidget>

#include <optional>

#include "rotorstudio/model/design_vector.hpp"

class QLabel;
class QPushButton;
class QTableView;

namespace rotorstudio::ui {

class BladePropertiesPlot;
class RotorDocument;
class RotorForm;
class SectionTableModel;

class RotorPanel : public QWidget {
  Q_OBJECT

 public:
  explicit RotorPanel(RotorDocument* document, QWidget* parent = nullptr);

  // Import or export `path`; return false, with the message shown, when it fails.
  bool importRotor(const QString& path);
  bool exportRotor(const QString& path);
  // The file dialogs behind the buttons (and the window's File menu).
  void importDialog();
  void exportDialog();
  // Adds a station after the selected one (before the last if none is); removes the selected.
  void addStation();
  void removeStation();
  void setEditable(bool editable);
  // The design drawn over the edited blade in the properties plot, named `label` (none: the
  // blade alone).
  void setDesign(const std::optional<model::DesignVector>& design, const QString& label);

  QString message() const;
  RotorForm* form() const { return form_; }
  QTableView* table() const { return table_; }
  SectionTableModel* model() const { return model_; }
  BladePropertiesPlot* propertiesPlot() const { return properties_; }

 signals:
  // After a rotor file was imported (and loaded into the document).
  void imported(const QString& path);
  // An import or export that failed: `title` says which, `message` why (as the panel shows it),
  // for the window to show whatever tab is in front.
  void fileFailed(const QString& title, const QString& message);

 private:
  void showMessage(const QString& text, bool error);
  int selectedRow() const;
  void showBlade();

  RotorDocument* document_;
  RotorForm* form_ = nullptr;
  SectionTableModel* model_ = nullptr;
  QTableView* table_ = nullptr;
  QPushButton* add_ = nullptr;
  QPushButton* remove_ = nullptr;
  QLabel* message_ = nullptr;
  BladePropertiesPlot* properties_ = nullptr;
  std::optional<model::DesignVector> design_;
  QString design_label_;
};

}  // namespace rotorstudio::ui
