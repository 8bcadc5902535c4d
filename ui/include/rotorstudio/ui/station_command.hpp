#pragma once
// StationCommand: a station added to or removed from the blade property table, undone by the
// opposite change. It keeps the station's properties, so undoing a removal restores it exactly.
#include <QUndoCommand>

#include "rotorstudio/model/section_properties.hpp"

namespace rotorstudio::ui {

class RotorDocument;

class StationCommand : public QUndoCommand {
 public:
  enum class Action { Insert, Remove };

  // `document` must outlive the command; `row` is where the station is (after an insert).
  StationCommand(RotorDocument* document, Action action, int row,
                 const model::SectionProperties& station);

  void redo() override;
  void undo() override;

 private:
  void insert();
  void remove();

  RotorDocument* document_;
  Action action_;
  int row_;
  model::SectionProperties station_;
};

}  // namespace rotorstudio::ui
