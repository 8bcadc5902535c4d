#pragma once
// RotorForm: the rotor's parameters (rotorParameters(): geometry, root condition and springs,
// airfoil, flight condition and trim, numerical model) as a validated form over a RotorDocument:
// C-locale spin boxes limited to each parameter's range, and combo boxes for choices. A change
// goes to RotorDocument::setValue; a refused one (a rule between parameters) puts the widget back
// to the rotor's value and emits editRefused with the reason. Undo, redo and loads update the
// widgets without feeding back into the document.
#include <QWidget>

#include <vector>

namespace rotorstudio::ui {

class RotorDocument;

class RotorForm : public QWidget {
  Q_OBJECT

 public:
  explicit RotorForm(RotorDocument* document, QWidget* parent = nullptr);

  // The editor of parameter `index` (a QDoubleSpinBox, QSpinBox or QComboBox, named after its
  // key), and the index of a key (-1 if none).
  QWidget* editor(int index) const { return editors_.at(static_cast<std::size_t>(index)); }
  static int indexOf(const QString& key);

 signals:
  void editRefused(const QString& message);

 private:
  QWidget* makeEditor(int index, QWidget* parent);
  void showValue(int index);
  void showAll();
  void edit(int index, double value);

  RotorDocument* document_;
  std::vector<QWidget*> editors_;
};

}  // namespace rotorstudio::ui
