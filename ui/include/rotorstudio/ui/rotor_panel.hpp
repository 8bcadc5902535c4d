#pragma once
// RotorPanel: the rotor editor tab: the parameter form (RotorForm) beside the blade property
// table (SectionTableModel in a QTableView with a SectionDelegate), buttons to add and remove
// stations and to import and export rotor files, and a message line that shows what was done or
// why an edit or a file was refused (naming the file, the key and the problem).
#include <QString>
#include <QWidget>

class QLabel;
class QPushButton;
class QTableView;

namespace rotorstudio::ui {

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

  QString message() const;
  RotorForm* form() const { return form_; }
  QTableView* table() const { return table_; }
  SectionTableModel* model() const { return model_; }

 signals:
  // After a rotor file was imported (and loaded into the document).
  void imported(const QString& path);
  // An import or export that failed: `title` says which, `message` why (as the panel shows it),
  // for the window to show whatever tab is in front.
  void fileFailed(const QString& title, const QString& message);

 private:
  void showMessage(const QString& text, bool error);
  int selectedRow() const;

  RotorDocument* document_;
  RotorForm* form_ = nullptr;
  SectionTableModel* model_ = nullptr;
  QTableView* table_ = nullptr;
  QPushButton* add_ = nullptr;
  QPushButton* remove_ = nullptr;
  QLabel* message_ = nullptr;
};

}  // namespace rotorstudio::ui
