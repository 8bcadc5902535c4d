#pragma once
// RotorDocument: the rotor the user edits, and the one a Run uses (MainWindow hands it to the
// SettingsPanel). It holds the only copy of the rotor's data: the blade property table
// (SectionTableModel) and the parameter form (RotorForm) read it here and edit it through
// setValue, insertStation and removeStation, which validate the edited rotor as a whole
// (model::validateRotor, the rules of the rotor file reader) and either refuse the edit, leaving
// the rotor untouched and returning a message that names the key and the problem, or record it
// on the undo stack as a command (SetRotorValueCommand, StationCommand) whose redo applies it.
//
// Loading a rotor (load, importFile: a rotor file, a session's study) is not an edit: it clears
// the undo history and marks the document clean, and edits made while it loads (widgets
// following the new values) are applied without being recorded. Exporting marks it clean too;
// the window shows "modified" while the undo stack is not clean.
#include <QObject>
#include <QString>

#include "rotorstudio/model/rotor_spec.hpp"
#include "rotorstudio/ui/rotor_value_key.hpp"

class QUndoCommand;
class QUndoStack;

namespace rotorstudio::ui {

class RotorDocument : public QObject {
  Q_OBJECT

 public:
  explicit RotorDocument(const model::RotorSpec& rotor, QObject* parent = nullptr);

  const model::RotorSpec& rotor() const { return rotor_; }
  QUndoStack* undoStack() const { return undo_; }
  int stationCount() const { return static_cast<int>(rotor_.sections.size()); }

  void load(const model::RotorSpec& rotor);
  // Reads a rotor file and loads it. On any problem returns the reader's message ("FILE: KEY:
  // PROBLEM") and leaves the rotor and its undo history untouched.
  QString importFile(const QString& path);
  // Writes the rotor as a rotor file; returns an empty string, or why not (naming the file).
  QString exportFile(const QString& path);

  // Edits; each returns an empty string when done (or when it changes nothing), otherwise the
  // reason it was refused. A new station goes before station `row` (1 <= row < count), midway
  // between its neighbours with interpolated properties; the first and the last station (x = 0
  // and x = 1) cannot be removed.
  QString setValue(const RotorValueKey& key, double value);
  QString insertStation(int row);
  QString removeStation(int row);

  // The changes themselves, unchecked and unrecorded: for the undo commands only.
  void applyValue(const RotorValueKey& key, double value);
  void applyInsert(int row, const model::SectionProperties& station);
  void applyRemove(int row);

 signals:
  void sectionValueChanged(int row, int column);
  void parameterChanged(int index);
  void stationAboutToBeInserted(int row);
  void stationInserted(int row);
  void stationAboutToBeRemoved(int row);
  void stationRemoved(int row);
  void aboutToLoad();
  void loaded();
  // After every change of any kind (edit, undo, redo, load).
  void changed();

 private:
  // Why `candidate` is not a valid rotor (empty if it is).
  static QString problemOf(const model::RotorSpec& candidate);
  // Pushes `command` (which applies it), or while loading applies and discards it.
  void record(QUndoCommand* command);

  model::RotorSpec rotor_;
  QUndoStack* undo_ = nullptr;
  bool loading_ = false;
};

}  // namespace rotorstudio::ui
