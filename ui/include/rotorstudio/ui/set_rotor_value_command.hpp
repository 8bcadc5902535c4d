#pragma once
// SetRotorValueCommand: one edit of one rotor value (a table cell or a parameter), undone by
// swapping its old and new values back into the RotorDocument. Repeated edits of the same value
// merge into one command (the first old value, the last new value), so stepping a spin box or
// retyping a cell is a single undo step.
#include <QUndoCommand>

#include "rotorstudio/ui/rotor_value_key.hpp"

namespace rotorstudio::ui {

class RotorDocument;

class SetRotorValueCommand : public QUndoCommand {
 public:
  static constexpr int kId = 0x524f;  // one id for every value: mergeWith compares the keys

  // `document` must outlive the command (it owns the undo stack).
  SetRotorValueCommand(RotorDocument* document, const RotorValueKey& key, double old_value,
                       double new_value);

  void redo() override;
  void undo() override;
  int id() const override { return kId; }
  bool mergeWith(const QUndoCommand* other) override;

  const RotorValueKey& key() const { return key_; }

 private:
  RotorDocument* document_;
  RotorValueKey key_;
  double old_value_, new_value_;
};

}  // namespace rotorstudio::ui
