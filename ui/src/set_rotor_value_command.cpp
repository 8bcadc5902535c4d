#include "rotorstudio/ui/set_rotor_value_command.hpp"

#include <QLocale>
#include <QObject>

#include "rotorstudio/ui/rotor_document.hpp"

namespace rotorstudio::ui {

SetRotorValueCommand::SetRotorValueCommand(RotorDocument* document, const RotorValueKey& key,
                                           double old_value, double new_value)
    : document_(document), key_(key), old_value_(old_value), new_value_(new_value) {
  setText(QObject::tr("set %1 to %2").arg(key.name(), QLocale::c().toString(new_value, 'g', 6)));
}

void SetRotorValueCommand::redo() {
  document_->applyValue(key_, new_value_);
}

void SetRotorValueCommand::undo() {
  document_->applyValue(key_, old_value_);
}

bool SetRotorValueCommand::mergeWith(const QUndoCommand* other) {
  const auto* next = static_cast<const SetRotorValueCommand*>(other);  // same id: same class
  if (next->key_ != key_)
    return false;
  new_value_ = next->new_value_;
  setText(next->text());
  return true;
}

}  // namespace rotorstudio::ui
